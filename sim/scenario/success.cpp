#include "sim/scenario/success.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mpcb::sim {

namespace {
constexpr double kTimeEps = 1e-9;

/// Arc length on the ego path of the farthest obstacle now (−∞: there is none).
double last_obstacle_s(const World& w) {
  double last = -std::numeric_limits<double>::infinity();
  for (const Agent& a : w.agents) {
    if (a.kind == AgentKind::kObstacle) last = std::max(last, w.road->ego_path->project(a.state_at(w.time).position).s);
  }
  return last;
}
}  // namespace

std::optional<std::size_t> first_collision(const World& w) {
  const OrientedBox ego = w.ego_footprint();
  for (std::size_t i = 0; i < w.agents.size(); ++i) {
    if (w.agents[i].present_at(w.time) && overlaps(ego, w.agents[i].footprint_at(w.time))) return i;
  }
  return std::nullopt;
}

bool off_road(const World& w) { return !w.road->drivable.contains(w.ego_footprint()); }

bool task_completed(const Scenario& sc, const World& w, double standstill) {
  const ReferencePath& path = *w.road->ego_path;
  const PathProjection pr = path.project(Vec2(w.ego.x, w.ego.y));
  const double half_l = 0.5 * w.ego_params.length;
  switch (sc.kind) {
    case ScenarioKind::kAL: {
      const AlSettings& x = sc.al();
      if (w.time < x.end_time - kTimeEps) return false;
      const double lane = w.road->lane_offsets[x.target_lane];
      const double heading = wrap_angle(w.ego.yaw - path.yaw(pr.s));
      return std::abs(pr.d - lane) < x.lateral_tolerance && std::abs(heading) < x.heading_tolerance;
    }
    case ScenarioKind::kOA: {
      const double last = last_obstacle_s(w);
      return std::isfinite(last) && pr.s + half_l > last + sc.oa().end_beyond_last;
    }
    case ScenarioKind::kTI:
      return pr.s - half_l >= w.road->junction_exit_s + sc.ti().exit_distance;
    case ScenarioKind::kSD: {
      const SdSettings& x = sc.sd();
      const double front = pr.s + half_l;
      const double line = w.road->stop_line_s;
      return standstill >= x.standstill_time - kTimeEps && front <= line &&
             front >= line - x.stop_window;
    }
  }
  return false;
}

TaskGoal task_goal(const Scenario& sc, const World& w) {
  TaskGoal g;
  const double half_l = 0.5 * w.ego_params.length;
  switch (sc.kind) {
    case ScenarioKind::kAL: {
      const AlSettings& x = sc.al();
      const double lane = w.road->lane_offsets[x.target_lane];
      g.d_min = lane - x.lateral_tolerance;
      g.d_max = lane + x.lateral_tolerance;
      g.heading_max = x.heading_tolerance;
      g.what = "in lane " + std::to_string(x.target_lane);
      break;
    }
    case ScenarioKind::kOA: {
      const double last = last_obstacle_s(w);
      if (std::isfinite(last)) g.s_min = last + sc.oa().end_beyond_last - half_l;
      g.what = "past the last obstacle";
      break;
    }
    case ScenarioKind::kTI:
      g.s_min = w.road->junction_exit_s + sc.ti().exit_distance + half_l;
      g.what = "out on the exit arm";
      break;
    case ScenarioKind::kSD: {
      const SdSettings& x = sc.sd();
      g.s_max = w.road->stop_line_s - half_l;
      g.s_min = g.s_max - x.stop_window;
      g.still_time = x.standstill_time;
      g.still_speed = x.standstill_speed;
      g.what = "standing at the stop line";
      break;
    }
  }
  return g;
}

Outcome EndMonitor::check(const World& w, double dt) {
  Outcome o;
  if (auto hit = first_collision(w)) {
    o.ended = true;
    o.reason = "collision:" + w.agents[*hit].name();
    o.agent_id = w.agents[*hit].id;
    return o;
  }
  if (off_road(w)) {
    o.ended = true;
    o.reason = "off_road";
    return o;
  }
  if (scenario_.kind == ScenarioKind::kSD && std::abs(w.ego.v) < scenario_.sd().standstill_speed) {
    standstill_ += dt;
  } else {
    standstill_ = 0.0;
  }
  if (task_completed(scenario_, w, standstill_)) {
    o.ended = true;
    o.success = true;
    return o;
  }
  if (w.time >= scenario_.time_limit() - kTimeEps) {
    o.ended = true;
    o.reason = "timeout";
  }
  return o;
}

}  // namespace mpcb::sim

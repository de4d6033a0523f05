#include "sim/drive/failure_explanation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "sim/road/reference_path.hpp"

namespace mpcb::sim {
namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

/// What the controller did over the last second of the drive.
std::string last_second(const DriveLog& log) {
  const std::size_t n = log.cycles.size();
  const auto window = static_cast<std::size_t>(std::lround(1.0 / log.control_period));
  const std::size_t from = n > window ? n - window : 0;
  int fallback = 0;
  double residual = 0.0;
  bool lane_change = false, stop = false;
  for (std::size_t i = from; i < n; ++i) {
    const CycleRecord& c = log.cycles[i];
    fallback += c.status != ControlStatus::kOk ? 1 : 0;
    residual = std::max(residual, std::isfinite(c.residual) ? c.residual : 1e300);
    lane_change = lane_change || c.task.lateral == builder::LateralTask::kLaneChange;
    stop = stop || c.task.longitudinal == builder::LongitudinalTask::kStop;
  }
  std::string s;
  if (lane_change) s += ", during a lane change";
  if (stop) s += ", with a stop task";
  if (fallback > 0) {
    s += format(", the plan untrusted (minimal-risk fallback) in %.0f of the last %.0f cycles", fallback,
                static_cast<double>(n - from));
  }
  if (residual > 1e3) s += format(", residual up to %.1e in the last second", residual);
  return s;
}

std::string collision(const DriveResult& r) {
  const DriveLog& log = r.log;
  const CycleRecord& c = log.cycles.back();
  std::size_t k = 0;
  while (k < log.agents.size() && log.agents[k].id != r.agent_id) ++k;
  const std::string who = r.reason.substr(r.reason.find(':') + 1);
  if (k == log.agents.size() || k >= c.agents.size()) return "collision with " + who;
  const AgentState& a = c.agents[k];
  const PlantState& e = c.ego;
  // The other's position and velocity in the ego's frame (x forward, y left).
  const double ce = std::cos(e.yaw), se = std::sin(e.yaw);
  const Vec2 rel = a.position - Vec2(e.x, e.y);
  const double ahead = ce * rel.x() + se * rel.y(), left = -se * rel.x() + ce * rel.y();
  const double vx = ce * a.velocity.x() + se * a.velocity.y(), vy = -se * a.velocity.x() + ce * a.velocity.y();
  const bool standing = e.v < 0.5;
  const std::string speed = standing ? "while standing" : format("at %.1f m/s", e.v);
  std::string what;
  if (log.agents[k].kind == AgentKind::kPedestrian) {
    if (standing) {
      // Which way it came: along the ego's line (from ahead or behind) or across it (from a side).
      const char* how = std::abs(vx) >= std::abs(vy) ? (vx < 0.0 ? "'s front, walking along its line" : "'s rear, walking along its line")
                                                     : (vy < 0.0 ? ", crossing from its left" : ", crossing from its right");
      what = who + " walked into the standing ego" + how;
    } else {
      const char* from = std::abs(vy) < 0.2 ? "" : (vy < 0.0) == (left > 0.0) ? " crossing towards the ego's path" : " walking away from its path";
      what = "hit " + who + from + " " + speed;
    }
  } else if (log.agents[k].kind == AgentKind::kObstacle) {
    what = "ran into " + who + " " + speed;
  } else if (ahead < -0.5 * log.agents[k].length && vx > e.v) {
    what = "hit from behind by " + who + " " + speed + format(" (it at %.1f m/s)", a.speed());
  } else if (ahead > 0.5 * log.agents[k].length && vx < e.v) {
    // A standing ego runs into nothing: the other came at it (a crossing or braking car's rear
    // does not, and the other case keeps its words).
    what = (standing && vx < 0.0 ? who + " drove into the standing ego's front" : "ran into " + who + " ahead " + speed) +
           format(" (it at %.1f m/s)", a.speed());
  } else {
    what = std::string("side collision with ") + who + (left > 0.0 ? " on the left " : " on the right ") + speed;
  }
  return what;
}

/// Where the ego in cycle `c` had a slower vehicle ahead of it and a faster one behind it in the
/// lane at `d_ref` (the nearest of each, within half a lane width of its centre): ", boxed in
/// there between vehicle/a ahead (… m/s) and vehicle/b behind (… m/s)"; "" otherwise.
std::string boxed_in(const DriveLog& log, const CycleRecord& c, const ReferencePath& path, double d_ref) {
  constexpr double kHalfLane = 1.75;  // [m]
  const double s_ego = path.project(Vec2(c.ego.x, c.ego.y)).s;
  int ahead = -1, behind = -1;
  double ds_ahead = std::numeric_limits<double>::infinity(), ds_behind = ds_ahead;
  for (std::size_t k = 0; k < log.agents.size() && k < c.agents.size(); ++k) {
    if (log.agents[k].kind != AgentKind::kVehicle) continue;
    const PathProjection p = path.project(c.agents[k].position);
    if (std::abs(p.d - d_ref) > kHalfLane) continue;
    const double ds = p.s - s_ego;
    if (ds >= 0.0 && ds < ds_ahead) ds_ahead = ds, ahead = static_cast<int>(k);
    if (ds < 0.0 && -ds < ds_behind) ds_behind = -ds, behind = static_cast<int>(k);
  }
  if (ahead < 0 || behind < 0) return "";
  const double v_ahead = c.agents[ahead].speed(), v_behind = c.agents[behind].speed();
  if (v_behind <= v_ahead) return "";
  return ", boxed in there between vehicle/" + std::to_string(log.agents[ahead].id) +
         format(" ahead (%.1f m/s) and vehicle/", v_ahead) + std::to_string(log.agents[behind].id) +
         format(" behind (%.1f m/s)", v_behind);
}

/// For a drive that timed out while changing lanes: how far the change had come, from the ego's
/// offset from its reference path against the lane it started in and the target lane's (the
/// task's d_ref) — waiting in its own lane (since when), part-way across, merged and then out of
/// the target lane again, or in the target lane.
/// "" when the last task was not a lane change or the log has no reference path.
std::string lane_change_progress(const DriveLog& log) {
  const builder::TaskCommand& task = log.cycles.back().task;
  if (task.lateral != builder::LateralTask::kLaneChange || log.ego_path.size() < 2) return "";
  const ReferencePath path = ReferencePath::fit(log.ego_path, 1e-3);
  const auto offset = [&](const CycleRecord& c) { return path.project(Vec2(c.ego.x, c.ego.y)).d; };
  const double start = offset(log.cycles.front()), end = offset(log.cycles.back());
  constexpr double kInLane = 0.5;  // [m] this close to a lane's centre the ego is in that lane
  if (std::abs(end - task.d_ref) < kInLane) return format(", in the target lane (%.1f m from its centre)", std::abs(end - task.d_ref));
  const auto in_own_lane = [&](const CycleRecord& c) { return std::abs(offset(c) - start) < kInLane; };
  const auto in_target_lane = [&](const CycleRecord& c) { return std::abs(offset(c) - task.d_ref) < kInLane; };
  if (!in_own_lane(log.cycles.back())) {
    // The stretch out of its own lane the drive ended in: when it began (the last cycle still in
    // its own lane), and whether the ego reached the target lane in it and when it last was there.
    double left = log.cycles.front().time;
    const CycleRecord *merged = nullptr, *last_merged = nullptr;
    for (const CycleRecord& c : log.cycles) {
      if (in_own_lane(c)) {
        left = c.time;
        merged = last_merged = nullptr;
      } else if (in_target_lane(c)) {
        if (!merged) merged = &c;
        last_merged = &c;
      }
    }
    if (merged) {
      return format(", merged into the target lane at %.1f s and left it again at %.1f s", merged->time, last_merged->time) +
             format(" (%.1f m from its centre at the end)", std::abs(end - task.d_ref)) +
             boxed_in(log, *last_merged, path, task.d_ref);
    }
    return format(", the lane change part-way: %.1f m of %.1f m across", std::abs(end - start), std::abs(task.d_ref - start)) +
           format(", out of its lane since %.1f s", left);
  }
  auto it = log.cycles.rbegin();
  // Back to the last cycle that was out of the starting lane (or the start of the drive).
  while (it != log.cycles.rend() && in_own_lane(*it)) ++it;
  const double since = it == log.cycles.rend() ? log.cycles.front().time : it->time;
  return it == log.cycles.rend()
             ? format(", never left its lane for the target lane (waited %.1f s for a gap)", log.cycles.back().time - since)
             : format(", back in its own lane since %.1f s (left it and returned; %.1f s waiting since)", since,
                      log.cycles.back().time - since);
}

}  // namespace

std::string explain_failure(const DriveResult& r) {
  if (r.success || r.log.cycles.empty()) return "";
  const CycleRecord& c = r.log.cycles.back();
  std::string what;
  if (r.reason.rfind("collision:", 0) == 0) {
    what = collision(r);
  } else if (r.reason == "off_road") {
    what = format("left the road at %.1f m/s", c.ego.v);
  } else if (r.reason == "timeout") {
    // How long it stood at the end, or how slowly it went.
    double stood = 0.0;
    for (auto it = r.log.cycles.rbegin(); it != r.log.cycles.rend() && it->ego.v < 0.5; ++it) {
      stood += r.log.control_period;
    }
    what = stood > 1.0 ? format("stood still for the last %.1f s", stood)
                       : format("still on its way at %.1f m/s", c.ego.v);
    what += lane_change_progress(r.log);
  } else if (r.reason == "solver_failure") {
    what = "no trusted plan: " + r.message;
  } else {
    what = r.reason;
  }
  return what + last_second(r.log);
}

}  // namespace mpcb::sim

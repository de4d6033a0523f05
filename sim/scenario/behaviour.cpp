#include "sim/scenario/behaviour.hpp"

#include <limits>

#include "sim/road/frenet.hpp"

namespace mpcb::sim {

namespace {

using builder::LateralTask;
using builder::LongitudinalTask;
using builder::TaskCommand;

/// Frenet position of an agent's centre on the ego path.
PathProjection on_ego_path(const World& w, const Agent& a) {
  return w.road->ego_path->project(a.state_at(w.time).position);
}

double nearest_lane_offset(const ScenarioRoad& road, double d) {
  double best = road.lane_offsets.front();
  for (double o : road.lane_offsets) {
    if (std::abs(o - d) < std::abs(best - d)) best = o;
  }
  return best;
}

class AlScript : public TaskScript {
 public:
  AlScript(const Scenario& sc) : sc_(sc), x_(sc.al()) {}
  TaskCommand command(const World& w) override {
    TaskCommand c;
    const double half_lane = 0.5 * x_.lane_width;
    if (w.time < x_.switch_time) {
      c.lateral = LateralTask::kLaneKeep;
      c.d_ref = 0.0;
      const PathProjection ego = w.road->ego_path->project(Vec2(w.ego.x, w.ego.y));
      int lead = -1;
      double best = std::numeric_limits<double>::infinity();
      for (const Agent& a : w.agents) {
        if (a.kind != AgentKind::kVehicle) continue;
        const Vec2 p = a.state_at(w.time).position;
        if ((p - Vec2(w.ego.x, w.ego.y)).norm() > sc_.simulation.observation_radius) continue;
        const PathProjection pr = w.road->ego_path->project(p);
        if (std::abs(pr.d) < half_lane && pr.s > ego.s && pr.s < best) {
          best = pr.s;
          lead = a.id;
        }
      }
      c.v_ref = x_.acc_speed;
      if (lead >= 0) {
        c.longitudinal = LongitudinalTask::kAdaptiveCruise;
        c.lead_id = lead;
        c.gap = x_.acc_gap;
      } else {
        c.longitudinal = LongitudinalTask::kConstantSpeed;
      }
    } else {
      c.lateral = LateralTask::kLaneChange;
      c.d_ref = w.road->lane_offsets[x_.target_lane];
      c.longitudinal = LongitudinalTask::kConstantSpeed;
      c.v_ref = x_.lane_change_speed;
    }
    return c;
  }

 private:
  const Scenario& sc_;
  const AlSettings& x_;
};

class OaScript : public TaskScript {
 public:
  OaScript(const Scenario& sc) : sc_(sc), x_(sc.oa()) {}
  TaskCommand command(const World& w) override {
    const ScenarioRoad& road = *w.road;
    const PathProjection ego = road.ego_path->project(Vec2(w.ego.x, w.ego.y));
    const double half_l = 0.5 * w.ego_params.length;
    const double front = ego.s + half_l, rear = ego.s - half_l;
    const double lane = nearest_lane_offset(road, ego.d);
    auto released = [&](const Agent& a, const PathProjection& pr) {
      return pr.s + 0.5 * a.length < rear - x_.avoid_release;
    };
    if (avoid_id_ >= 0) {
      for (const Agent& a : w.agents) {
        if (a.id == avoid_id_ && released(a, on_ego_path(w, a))) avoid_id_ = -1;
      }
    }
    if (avoid_id_ < 0) {
      double best = std::numeric_limits<double>::infinity();
      for (const Agent& a : w.agents) {
        if (a.kind != AgentKind::kObstacle) continue;
        const PathProjection pr = on_ego_path(w, a);
        if (std::abs(pr.d - lane) >= 0.5 * x_.lane_width || released(a, pr)) continue;
        const double ahead = pr.s - 0.5 * a.length - front;
        if (ahead < x_.avoid_trigger && ahead < best) {
          best = ahead;
          avoid_id_ = a.id;
          avoid_lane_ = lane;
        }
      }
    }
    TaskCommand c;
    c.longitudinal = LongitudinalTask::kConstantSpeed;
    c.v_ref = x_.cruise_speed;
    if (avoid_id_ >= 0) {
      c.lateral = LateralTask::kAvoid;
      c.avoid_id = avoid_id_;
      c.d_ref = avoid_lane_;
    } else {
      c.lateral = LateralTask::kLaneKeep;
      c.d_ref = lane;
    }
    return c;
  }

 private:
  const Scenario& sc_;
  const OaSettings& x_;
  int avoid_id_ = -1;
  double avoid_lane_ = 0.0;
};

class TiScript : public TaskScript {
 public:
  TiScript(const Scenario& sc) : x_(sc.ti()) {}
  TaskCommand command(const World& w) override {
    const double s = w.ego_s(), half_l = 0.5 * w.ego_params.length;
    const bool near = s + half_l >= w.road->junction_entry_s - x_.near_distance &&
                      s - half_l <= w.road->junction_exit_s + x_.near_distance;
    TaskCommand c;
    c.lateral = LateralTask::kLaneKeep;
    c.d_ref = 0.0;
    c.longitudinal = LongitudinalTask::kConstantSpeed;
    c.v_ref = near ? x_.speed_near : x_.speed_far;
    return c;
  }

 private:
  const TiSettings& x_;
};

class SdScript : public TaskScript {
 public:
  SdScript(const Scenario& sc) : x_(sc.sd()) {}
  TaskCommand command(const World& w) override {
    const double front = w.ego_s() + 0.5 * w.ego_params.length;
    if (w.road->stop_line_s - front < x_.stop_trigger) stopping_ = true;
    TaskCommand c;
    c.lateral = LateralTask::kLaneKeep;
    c.d_ref = 0.0;
    c.v_ref = x_.cruise_speed;
    if (stopping_) {
      c.longitudinal = LongitudinalTask::kStop;
      c.s_stop = w.road->stop_line_s;
    } else {
      c.longitudinal = LongitudinalTask::kConstantSpeed;
    }
    return c;
  }

 private:
  const SdSettings& x_;
  bool stopping_ = false;
};

}  // namespace

std::unique_ptr<TaskScript> make_task_script(const Scenario& sc) {
  switch (sc.kind) {
    case ScenarioKind::kAL: return std::make_unique<AlScript>(sc);
    case ScenarioKind::kOA: return std::make_unique<OaScript>(sc);
    case ScenarioKind::kTI: return std::make_unique<TiScript>(sc);
    case ScenarioKind::kSD: return std::make_unique<SdScript>(sc);
  }
  return nullptr;
}

}  // namespace mpcb::sim

#include "commonroad/goal_task.hpp"

#include <algorithm>
#include <cmath>

#include "commonroad/judge.hpp"
#include "commonroad/reference_line.hpp"

namespace mpcb::commonroad {

GoalTask::GoalTask(const Scenario& sc, const RoadArea& road, const PlanningProblem& pp, const Route& route,
                   const sim::ScenarioRoad& ego_road, GoalTaskSettings settings)
    : sc_(sc), pp_(pp), road_(ego_road), st_(settings), v0_(pp.initial.velocity) {
  const sim::ReferencePath& path = *ego_road.ego_path;
  ReferenceLineSettings fine;
  fine.passes = 0;  // resampled, not smoothed
  for (const Vec2& p : smooth(route_centre_line(sc, route), fine)) {
    const sim::PathProjection pr = path.project(p);
    if (!centre_s_.empty() && pr.s <= centre_s_.back()) continue;  // keep s increasing
    centre_s_.push_back(pr.s);
    centre_d_.push_back(pr.d);
  }
  const double s0 = path.project(pp.initial.position).s;
  for (const GoalState& g : pp.goals) {
    if (!g.has_position()) continue;
    // The first stretch of the path ahead of the start that lies in the goal's position.
    std::optional<std::pair<double, double>> stretch;
    for (double s = std::max(0.0, s0); s <= path.length(); s += 0.5) {
      const bool in = position_in_goal(road, g, path.point(s));
      if (in && !stretch) stretch = std::make_pair(s, s);
      else if (in) stretch->second = s;
      else if (stretch) break;
    }
    if (stretch) {
      goal_stretch_ = stretch;
      goal_ = &g;
      break;
    }
  }
  if (!goal_) goal_ = &pp.goals.front();
  for (std::size_t i = 0; i < ego_road.ego_chain.size(); ++i) {
    const CrLanelet& l = sc.lanelet(ego_road.ego_chain[i]);
    if (!l.stop_line || l.stop_line->traffic_lights.empty()) continue;
    const Vec2 mid = l.stop_line->points ? Vec2(0.5 * (l.stop_line->points->first + l.stop_line->points->second))
                                         : Vec2(0.5 * (l.left.back() + l.right.back()));
    stop_lines_.push_back({path.project(mid).s, l.stop_line->traffic_lights});
  }
}

double GoalTask::centre_offset(double s) const {
  if (centre_s_.empty()) return 0.0;
  const auto it = std::lower_bound(centre_s_.begin(), centre_s_.end(), s);
  if (it == centre_s_.begin()) return centre_d_.front();
  if (it == centre_s_.end()) return centre_d_.back();
  const std::size_t i = static_cast<std::size_t>(it - centre_s_.begin());
  const double f = (s - centre_s_[i - 1]) / (centre_s_[i] - centre_s_[i - 1]);
  return (1.0 - f) * centre_d_[i - 1] + f * centre_d_[i];
}

std::optional<double> GoalTask::speed_limit(double s) const {
  std::size_t k = 0;
  while (k + 1 < road_.ego_chain_s.size() && s >= road_.ego_chain_s[k + 1]) ++k;
  std::optional<double> limit;
  for (int id : sc_.lanelet(road_.ego_chain[k]).traffic_signs) {
    if (const TrafficSign* sign = sc_.find_sign(id)) {
      if (const auto v = sign->speed_limit()) limit = limit ? std::min(*limit, *v) : *v;
    }
  }
  return limit;
}

builder::TaskCommand GoalTask::command(const builder::Observation& obs, int step) const {
  builder::TaskCommand task;
  task.lateral = builder::LateralTask::kLaneKeep;
  const double s = obs.ego.s, v = obs.ego.v;
  // Averaged over a few metres ahead: the raw centre line jumps where lanelets do not line up.
  double d_ref = 0.0;
  for (int k = 0; k < 5; ++k) d_ref += centre_offset(s + st_.centre_lookahead * (0.5 + 0.5 * k)) / 5.0;
  task.d_ref = std::clamp(d_ref, -st_.max_centre_offset, st_.max_centre_offset);
  double limit = speed_limit(s).value_or(st_.default_speed_limit);
  {
    const sim::ReferencePath& path = *road_.ego_path;
    double kappa = 0.0;
    for (double x = s; x <= s + std::max(15.0, 3.0 * v); x += 1.0) kappa = std::max(kappa, std::fabs(path.curvature(x)));
    if (kappa > 1e-6) limit = std::min(limit, std::sqrt(st_.lateral_acceleration / kappa));
  }
  double v_des = std::min(limit, std::max(v0_, 0.5 * limit));
  bool stand_at_goal = false;
  if (goal_stretch_) {
    const double s_goal = goal_stretch_->first + std::min(st_.goal_depth, 0.5 * (goal_stretch_->second - goal_stretch_->first));
    const double t_goal = goal_->time.lo * sc_.dt + std::min(1.0, 0.5 * (goal_->time.hi - goal_->time.lo) * sc_.dt);
    const double t_left = t_goal - obs.time;
    if (t_left > 0.5) {
      v_des = std::clamp((s_goal - s) / t_left, 0.0, limit);
      // Early: rather than crawl, stop at the goal point and wait for its time.
      if (s < s_goal && v_des < 0.5 * v && s_goal - s < v * v / (2.0 * st_.comfortable_deceleration) + 10.0) {
        task.longitudinal = builder::LongitudinalTask::kStop;
        task.s_stop = s_goal + 0.5 * ego_length_;
        return task;
      }
    }
    if (goal_->velocity && s > goal_stretch_->first - 30.0) {
      v_des = std::min(limit, 0.5 * (goal_->velocity->lo + goal_->velocity->hi));
    }
    stand_at_goal = goal_->velocity && goal_->velocity->hi < st_.standstill_speed;
    if (stand_at_goal) {
      task.longitudinal = builder::LongitudinalTask::kStop;
      task.s_stop = s_goal + 0.5 * ego_length_;
      return task;
    }
  } else if (goal_->velocity) {
    v_des = std::min(limit, 0.5 * (goal_->velocity->lo + goal_->velocity->hi));
  }
  // A light ahead that will be red when the ego gets there, and that it can still stop for.
  const double front = s + 0.5 * ego_length_;
  for (const PathStopLine& line : stop_lines_) {
    if (line.s < front - 0.5 || line.s > front + 60.0) continue;
    const double arrival = (line.s - front) / std::max(v, 0.1) / sc_.dt;  // [steps]
    bool stop = false;
    for (int id : line.lights) {
      const TrafficLight* light = sc_.find_light(id);
      if (!light) continue;
      const int red_in = light->steps_until_red(step);
      stop = stop || (red_in >= 0 && red_in <= arrival);
    }
    if (stop && line.s - front >= v * v / (2.0 * st_.comfortable_deceleration)) {
      task.longitudinal = builder::LongitudinalTask::kStop;
      task.s_stop = line.s;
      return task;
    }
  }
  // The nearest vehicle ahead in the lane.
  const builder::AgentObservation* lead = nullptr;
  for (const builder::AgentObservation& a : obs.agents) {
    if (a.kind != builder::AgentKind::kVehicle) continue;
    if (a.s <= s || a.s - s > st_.lead_distance || std::fabs(a.d) > st_.lane_half_width || std::fabs(a.heading) > 0.6) continue;
    if (!lead || a.s < lead->s) lead = &a;
  }
  task.v_ref = v_des;
  if (lead) {
    const double gap_now = lead->s - s - 0.5 * (lead->length + ego_length_);
    const double gap = std::max(st_.min_gap, st_.time_gap * v);
    if (lead->vs < v_des || gap_now < 1.5 * gap) {
      task.longitudinal = builder::LongitudinalTask::kAdaptiveCruise;
      task.lead_id = lead->id;
      task.gap = gap;
      return task;
    }
  }
  task.longitudinal = builder::LongitudinalTask::kConstantSpeed;
  return task;
}

}  // namespace mpcb::commonroad

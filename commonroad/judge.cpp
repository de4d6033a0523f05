#include "commonroad/judge.hpp"

#include <cmath>

namespace mpcb::commonroad {

namespace {
constexpr double kTimeEps = 1e-9;

sim::OrientedBox ego_box(const VehicleType& t, const KsState& s) {
  return {Vec2(s.x, s.y), s.orientation, t.length, t.width};
}
}  // namespace

bool position_in_goal(const RoadArea& road, const GoalState& g, const Vec2& p) {
  if (!g.has_position()) return true;
  const BPoint q(p.x(), p.y());
  for (int id : g.position_lanelets) {
    if (bg::covered_by(q, road.polygon(id))) return true;
  }
  return !g.position_shapes.empty() && bg::covered_by(q, place_shape(g.position_shapes, Vec2::Zero(), 0.0));
}

bool satisfies(const Scenario& sc, const RoadArea& road, const GoalState& g, const KsState& s) {
  (void)sc;
  if (s.time < g.time.lo - kTimeEps || s.time > g.time.hi + kTimeEps) return false;
  if (g.velocity && !g.velocity->contains(s.velocity)) return false;
  if (g.orientation) {
    const double d = sim::wrap_angle(s.orientation - g.orientation->lo);
    const double w = sim::wrap_angle(g.orientation->hi - g.orientation->lo);
    if (!(d >= 0.0 && d <= w)) return false;
  }
  return position_in_goal(road, g, Vec2(s.x, s.y));
}

bool goal_reached(const Scenario& sc, const RoadArea& road, const PlanningProblem& pp, const KsState& s) {
  for (const GoalState& g : pp.goals) {
    if (satisfies(sc, road, g, s)) return true;
  }
  return false;
}

BMultiPolygon occupancy_at(const Obstacle& o, int step) {
  if (o.is_static) return place_shape(o.shape, o.states[0].position, o.states[0].orientation);
  if (step < o.first_step() || step > o.last_step()) return {};
  const CrState& s = o.states[static_cast<std::size_t>(step - o.first_step())];
  return place_shape(o.shape, s.position, s.orientation);
}

std::optional<std::string> obstacle_collision(const Scenario& sc, const VehicleType& t, const KsState& s,
                                              const std::set<int>& excluded) {
  const BPolygon ego = box_polygon(ego_box(t, s));
  const double reach = std::hypot(t.length, t.width);
  for (const Obstacle& o : sc.obstacles) {
    if (excluded.count(o.id)) continue;
    if (!o.is_static && (s.time < o.first_step() || s.time > o.last_step())) continue;
    const CrState& st = o.is_static ? o.states[0] : o.states[static_cast<std::size_t>(s.time - o.first_step())];
    // Far obstacles cannot touch: skip the polygon test.
    double extent = 0.0;
    for (const ShapeElement& e : o.shape) {
      extent = std::max(extent, e.center.norm() + std::hypot(e.length, e.width) + e.radius);
      for (const Vec2& v : e.vertices) extent = std::max(extent, v.norm());
    }
    if ((st.position - Vec2(s.x, s.y)).norm() > reach + extent) continue;
    if (bg::intersects(ego, occupancy_at(o, s.time))) return o.type + "/" + std::to_string(o.id);
  }
  return std::nullopt;
}

Verdict judge(const Scenario& sc, const RoadArea& road, const PlanningProblem& pp, const std::vector<KsState>& traj,
              const VehicleType& t, const std::set<int>& excluded) {
  Verdict v;
  if (traj.empty()) {
    v.reason = "bad_start";
    return v;
  }
  const KsState& s0 = traj.front();
  v.correct_start = s0.time == pp.initial.time && std::fabs(s0.x - pp.initial.position.x()) <= 0.1 &&
                    std::fabs(s0.y - pp.initial.position.y()) <= 0.1 &&
                    std::fabs(s0.orientation - pp.initial.orientation) <= 0.1 &&
                    std::fabs(s0.velocity - pp.initial.velocity) <= 2.0;
  for (const KsState& s : traj) {
    if (!v.goal_reached && goal_reached(sc, road, pp, s)) {
      v.goal_reached = true;
      v.goal_step = s.time;
    }
    if (v.collision_step < 0) {
      if (auto c = obstacle_collision(sc, t, s, excluded)) {
        v.collision_step = s.time;
        v.collision_with = *c;
      }
    }
    if (v.off_road_step < 0 && !road.contains(ego_box(t, s))) {
      v.off_road_step = s.time;
      v.off_road_length = road.outside_length(ego_box(t, s));
    }
  }
  v.feasibility = check_ks_feasibility(traj, t, sc.dt);
  // The earliest failure; at equal steps in the order of the header.
  std::vector<std::pair<int, std::string>> failures;
  if (!v.correct_start) failures.emplace_back(s0.time, "bad_start");
  if (v.collision_step >= 0) failures.emplace_back(v.collision_step, "collision:" + v.collision_with);
  if (v.off_road_step >= 0) failures.emplace_back(v.off_road_step, "off_road");
  if (!v.feasibility.feasible) failures.emplace_back(v.feasibility.first_infeasible, "infeasible");
  if (!v.goal_reached) failures.emplace_back(traj.back().time, "goal_not_reached");
  if (!failures.empty()) {
    const auto first = std::min_element(failures.begin(), failures.end(),
                                        [](const auto& a, const auto& b) { return a.first < b.first; });
    v.failing_step = first->first;
    v.reason = first->second;
  }
  v.valid = v.reason.empty();
  return v;
}

}  // namespace mpcb::commonroad

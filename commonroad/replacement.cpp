#include "commonroad/replacement.hpp"

#include <algorithm>
#include <cmath>

#include "commonroad/recorded_agents.hpp"

namespace mpcb::commonroad {

namespace {
const std::vector<std::string> kVehicleTypes{"car", "truck", "bus", "motorcycle", "priorityVehicle", "taxi", "unknown"};

/// Recorded acceleration of `o` at step k (velocity difference to the previous step; 0 outside).
double recorded_acceleration(const Obstacle& o, int k, double dt) {
  if (k - 1 < o.first_step() || k > o.last_step()) return 0.0;
  const CrState& a = o.states[static_cast<std::size_t>(k - 1 - o.first_step())];
  const CrState& b = o.states[static_cast<std::size_t>(k - o.first_step())];
  if (!a.has_velocity || !b.has_velocity) return 0.0;
  return (b.velocity - a.velocity) / dt;
}
}  // namespace

std::vector<ReplacementProblem> replacement_problems(const Scenario& sc, const ReplacementSettings& st) {
  std::vector<ReplacementProblem> out;
  for (const Obstacle& o : sc.obstacles) {
    if (o.is_static || std::find(kVehicleTypes.begin(), kVehicleTypes.end(), o.type) == kVehicleTypes.end()) continue;
    if (o.last_step() - o.first_step() + 1 < st.min_steps) continue;
    const CrState& first = o.states.front();
    const CrState& last = o.states.back();
    if ((last.position - first.position).norm() < st.min_travel) continue;
    ReplacementProblem r;
    r.obstacle_id = o.id;
    PlanningProblem& p = r.problem;
    p.id = o.id;
    p.line = o.line;
    p.initial = first;
    p.initial.yaw_rate = 0.0;
    p.initial.slip_angle = 0.0;
    if (!p.initial.has_velocity) {
      p.initial.velocity = (o.states[1].position - first.position).norm() / sc.dt;
      p.initial.has_velocity = true;
    }
    GoalState g;
    g.time = {static_cast<double>(last.time - st.time_tolerance), static_cast<double>(last.time + st.time_tolerance)};
    ShapeElement box;
    box.kind = ShapeElement::Kind::kRectangle;
    box.length = std::max(st.goal_length, shape_extent(o.shape).first + 4.0);
    box.width = st.goal_width;
    box.orientation = last.orientation;
    box.center = last.position;
    g.position_shapes.push_back(box);
    p.goals.push_back(g);
    out.push_back(std::move(r));
  }
  return out;
}

std::string classify_collision(const Scenario& sc, int replaced_id, int other_id, const std::vector<KsState>& traj, int step,
                               const ReplacementSettings& st) {
  const Obstacle* other = sc.find_obstacle(other_id);
  const Obstacle* replaced = sc.find_obstacle(replaced_id);
  if (!other || !replaced || other->is_static || step < other->first_step() || step > other->last_step()) return "ego_at_fault";
  const KsState* ego = nullptr;
  const KsState* before = nullptr;
  for (const KsState& s : traj) {
    if (s.time == step) ego = &s;
    if (s.time == step - 1) before = &s;
  }
  if (!ego) return "ego_at_fault";
  const Vec2 rel = other->states[static_cast<std::size_t>(step - other->first_step())].position - Vec2(ego->x, ego->y);
  const double along = rel.dot(sim::heading_vector(ego->orientation));
  if (along >= 0.0) return "ego_at_fault";  // the other is level or ahead: not hit from behind
  const double ego_accel = before ? (ego->velocity - before->velocity) / sc.dt : 0.0;
  const double recorded = recorded_acceleration(*replaced, step, sc.dt);
  return ego_accel >= recorded - st.braking_margin ? "rear_end_unreactive" : "ego_at_fault";
}

}  // namespace mpcb::commonroad

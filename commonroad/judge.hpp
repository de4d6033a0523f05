#pragma once
/// CommonRoad's verdict on an ego trajectory (`solution_checker.valid_solution`,
/// ../shared/COMMONROAD.md §7), re-implemented, on the states at steps k0, k0 + 1, ...:
///  1. goal reached: some state satisfies every field of one goal state (time step in the
///     interval, position point in the goal shapes/lanelets with their boundary, velocity in its
///     interval, orientation in the wrap-safe angle interval);
///  2. correct start: first time = initial time, position and orientation within 0.1 (plain, not
///     wrapped), velocity within 2.0;
///  3. no obstacle collision: at no step does the vehicle type's rectangle (centred on the state
///     position, rotated by the orientation) intersect a dynamic obstacle present at that step
///     or a static obstacle;
///  4. no road-boundary collision: at every step the rectangle lies in the union of all lanelets
///     (the rule CommonRoad's boundary band enforces; see RoadArea::contains for the tolerance);
///  5. kinematic feasibility of the KS trajectory (commonroad/ks_feasibility.hpp).
/// The reason is that of the earliest failing step: "bad_start" (step k0), "collision:<type>/<id>",
/// "off_road", "infeasible" (the transition's first step), "goal_not_reached" (the last step);
/// at equal steps in this order.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "commonroad/ks_feasibility.hpp"
#include "commonroad/road_area.hpp"
#include "commonroad/vehicle_type.hpp"

namespace mpcb::commonroad {

struct Verdict {
  bool valid = false;
  std::string reason;          ///< "" when valid; else the earliest failure (see above)
  int failing_step = -1;       ///< its step (the transition's first step for "infeasible")
  bool goal_reached = false;
  int goal_step = -1;          ///< first step that satisfies a goal state
  bool correct_start = false;
  int collision_step = -1;     ///< first step with an obstacle collision
  std::string collision_with;  ///< "<type>/<id>"
  int off_road_step = -1;      ///< first step off the road
  double off_road_length = 0.0;  ///< [m] of the footprint's outline outside the road then
  FeasibilityReport feasibility;
};

/// Whether `p` lies in the goal's position (its lanelets' polygons or its shapes, boundary
/// included); true for a goal without a position.
bool position_in_goal(const RoadArea& road, const GoalState& goal, const Vec2& p);
/// Whether `state` satisfies goal `goal` (item 1).
bool satisfies(const Scenario& scenario, const RoadArea& road, const GoalState& goal, const KsState& state);
bool goal_reached(const Scenario& scenario, const RoadArea& road, const PlanningProblem& problem, const KsState& state);
/// The first obstacle (not in `excluded`) the vehicle's rectangle at `state` intersects at its
/// step, as "<type>/<id>".
std::optional<std::string> obstacle_collision(const Scenario& scenario, const VehicleType& type, const KsState& state,
                                              const std::set<int>& excluded = {});
/// The obstacle's occupancy at step k (empty if it is not present then).
BMultiPolygon occupancy_at(const Obstacle& obstacle, int step);

/// Items 1–5 on the whole trajectory.
Verdict judge(const Scenario& scenario, const RoadArea& road, const PlanningProblem& problem,
              const std::vector<KsState>& trajectory, const VehicleType& type, const std::set<int>& excluded = {});

}  // namespace mpcb::commonroad

#pragma once
/// The ego's route on the lanelet graph: from the lanelet it starts in to a lanelet of the goal
/// region, along successors, with lane changes through same-direction neighbours where the
/// route needs them (a lane change costs `lane_change_cost` metres more than driving on). A
/// goal without a position (only a time interval) is a route straight on, along the successor
/// that turns least at every split, for at least `min_length`. Lanelets of the types a car must
/// not use (sidewalk, crosswalk, bicycleLane, busLane) are avoided unless the ego starts in one.

#include <string>
#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "commonroad/road_area.hpp"

namespace mpcb::commonroad {

/// Driving through `lanelet`; with `change_from` ≥ 0 the route enters it by a lane change from
/// its neighbour `change_from` along that neighbour's length (the reference blends from the
/// neighbour's centre line into this one's).
struct RouteStep {
  int lanelet = 0;
  int change_from = -1;
};

struct Route {
  std::vector<RouteStep> steps;
  int reaches_goal_at = -1;  ///< index in steps of the first goal lanelet (-1: no position goal)
  std::string describe() const;  ///< "43648 → 43616 → …", lane changes as "a ⇒ b"
};

struct RouteSettings {
  double lane_change_cost = 30.0;  ///< [m]
  double min_length = 100.0;       ///< [m] route length without a position goal, and beyond one
  double max_heading_error = 1.2;  ///< [rad] a start lanelet runs within this of the ego's heading
};

/// Throws std::runtime_error naming the planning problem when no route exists.
Route plan_route(const Scenario& scenario, const RoadArea& road, const PlanningProblem& problem,
                 const RouteSettings& settings = {});

/// Whether lanelet `id` is part of the goal state's position (one of its lanelets, or a lanelet
/// that holds the centre of one of its shapes).
/// With `touching`, a lanelet that meets a shape anywhere (the fallback when none holding a
/// centre can be reached).
bool lanelet_in_goal(const Scenario& scenario, const RoadArea& road, const GoalState& goal, int id, bool touching = false);

/// Heading of the lanelet's centre line at the vertex nearest to `p`.
double lanelet_heading_at(const CrLanelet& lanelet, const Vec2& p);
double polyline_length(const Polyline& line);

}  // namespace mpcb::commonroad

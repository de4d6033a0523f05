#pragma once
/// The task command of a CommonRoad drive, derived from the planning problem's goal and the map
/// (the behaviour layer of these drives):
///  - lateral: lane keep on the route's reference path, with d_ref the offset of the route's
///    unsmoothed centre line from the path, averaged from 0.5 to 2.5 `centre_lookahead` ahead
///    and at most `max_centre_offset` (the smoothed path cuts corners; the ego keeps nearer to
///    the lane's centre, lane changes included);
///  - the desired speed v_des: with a goal position and time, the speed that brings the ego to
///    a point `goal_depth` into the goal stretch of the path (at most its middle) at the start
///    of the goal time interval (+ up to 1 s, at most half the interval), (s_goal − s)/(t_goal − t); with a velocity interval, its middle once the goal stretch is
///    near; with a time interval only, the initial speed (at least half the limit); always at
///    most the speed limit of the lanelet under the ego (its speed-limit signs, else
///    `default_speed_limit`), and at most √(lateral_acceleration / |κ|) for the largest
///    curvature of the path within the next max(15 m, 3 s) (slow in turns: the KS feasibility
///    check tolerates 2 cm of tyre slip per step);
///  - longitudinal: Stop at the goal where its velocity interval asks to stand (upper end below
///    `standstill_speed`), and at the goal point when the ego would get there too early (v_des
///    below half the speed, the point within stopping distance + 10 m): it waits there; Stop at a stop line ahead whose traffic light will show red by the time
///    the ego reaches it at its current speed (a yellow it can pass before the red is passed),
///    while the ego can still stop before it with `comfortable_deceleration`; adaptive cruise behind
///    the nearest vehicle ahead in the ego's lane (|d| < lane_half_width, heading within 0.6 rad)
///    when it is close or slower than v_des; constant speed v_des otherwise.

#include <optional>
#include <vector>

#include "builder/observation.hpp"
#include "builder/task_command.hpp"
#include "commonroad/cr_scenario.hpp"
#include "commonroad/road_area.hpp"
#include "commonroad/route.hpp"
#include "sim/road/scenario_road.hpp"

namespace mpcb::commonroad {

struct GoalTaskSettings {
  double default_speed_limit = 13.89;   ///< [m/s] on lanelets without a speed-limit sign (50 km/h)
  double standstill_speed = 0.5;        ///< [m/s]
  double lane_half_width = 1.8;         ///< [m]
  double lead_distance = 60.0;          ///< [m] a lead farther ahead is not followed
  double time_gap = 1.5;                ///< [s] ACC target gap = max(min_gap, time_gap·v)
  double min_gap = 5.0;                 ///< [m]
  double comfortable_deceleration = 4.0;  ///< [m/s²] for red lights
  double goal_depth = 20.0;             ///< [m] into the goal stretch (at most its middle)
  double lateral_acceleration = 3.0;    ///< [m/s²] in turns
  double centre_lookahead = 3.0;        ///< [m]
  double max_centre_offset = 0.5;       ///< [m] |d_ref| at most
};

/// A stop line on the path with its traffic lights.
struct PathStopLine {
  double s = 0.0;  ///< arc length of the line on the reference path
  std::vector<int> lights;
};

class GoalTask {
 public:
  GoalTask(const Scenario& scenario, const RoadArea& road, const PlanningProblem& problem, const Route& route,
           const sim::ScenarioRoad& ego_road, GoalTaskSettings settings);

  builder::TaskCommand command(const builder::Observation& observation, int step) const;
  /// The ego's length (bumpers are centre ± length/2 along the path).
  void set_ego_length(double length) { ego_length_ = length; }
  /// Speed limit at arc length s of the path [m/s]; nullopt where no sign sets one.
  std::optional<double> speed_limit(double s) const;
  const std::vector<PathStopLine>& stop_lines() const { return stop_lines_; }
  /// Offset of the route's centre line from the path at arc length s.
  double centre_offset(double s) const;
  /// The goal stretch of the path [s_lo, s_hi] (none without a position goal).
  std::optional<std::pair<double, double>> goal_stretch() const { return goal_stretch_; }

 private:
  const Scenario& sc_;
  const PlanningProblem& pp_;
  const sim::ScenarioRoad& road_;
  GoalTaskSettings st_;
  std::optional<std::pair<double, double>> goal_stretch_;
  const GoalState* goal_ = nullptr;  ///< the goal state aimed at
  std::vector<PathStopLine> stop_lines_;
  std::vector<double> centre_s_, centre_d_;  ///< the raw centre line on the path, by s
  double v0_ = 0.0;
  double ego_length_ = 4.5;
};

}  // namespace mpcb::commonroad

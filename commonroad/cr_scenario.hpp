#pragma once
/// A CommonRoad 2020a scenario file as read (docs/commonroad.md, ../shared/COMMONROAD.md §1–5):
/// lanelets, traffic signs and lights, obstacles and planning problems, in the file's own terms
/// (ids, steps, SI units). Every element keeps the line it was read from, for later messages.
/// The importer (commonroad/importer.hpp) produces it only when the whole file is valid.

#include <optional>
#include <string>
#include <vector>

#include "sim/road/lanelet.hpp"

namespace mpcb::commonroad {

using sim::Polyline;
using sim::Vec2;

/// A closed interval [lo, hi] (an `exact` value has lo = hi).
struct Interval {
  double lo = 0.0, hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
};

/// One element of a shape: a rectangle (centred on `center`, `length` along `orientation`), a
/// circle or a polygon, in the frame the shape is given in (an obstacle's own frame, or the world
/// for goal regions and occupancies).
struct ShapeElement {
  enum class Kind { kRectangle, kCircle, kPolygon };
  Kind kind = Kind::kRectangle;
  double length = 0.0, width = 0.0, orientation = 0.0;  ///< rectangle
  double radius = 0.0;                                  ///< circle
  Vec2 center = Vec2::Zero();                           ///< rectangle, circle
  Polyline vertices;                                    ///< polygon
};
/// Several elements are their union (a shape group).
using Shape = std::vector<ShapeElement>;

/// A recorded or initial state; optional fields are NaN when absent.
struct CrState {
  int time = 0;
  Vec2 position = Vec2::Zero();
  double orientation = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
  double yaw_rate = 0.0;
  double slip_angle = 0.0;
  bool has_velocity = false, has_acceleration = false;
};

struct StopLine {
  std::optional<std::pair<Vec2, Vec2>> points;  ///< none: the lanelet's end
  std::vector<int> traffic_signs, traffic_lights;
};

struct CrLanelet {
  int id = 0;
  int line = 0;
  Polyline left, right;
  std::string left_marking = "unknown", right_marking = "unknown";
  std::vector<int> successors, predecessors;
  std::optional<sim::Neighbour> adjacent_left, adjacent_right;
  std::optional<StopLine> stop_line;
  std::vector<std::string> types;
  std::vector<int> traffic_signs, traffic_lights;

  bool has_type(const std::string& type) const;
  Polyline centre_line() const;
};

struct TrafficSignElement {
  std::string sign_id;  ///< country-specific: "274" (DEU/FRA/ARG max speed), "R2-1" (USA), ...
  std::vector<std::string> values;
};

struct TrafficSign {
  int id = 0;
  int line = 0;
  std::vector<TrafficSignElement> elements;
  std::optional<Vec2> position;
  bool is_virtual = false;
  /// The maximum speed [m/s] this sign sets, if it is a speed-limit sign.
  std::optional<double> speed_limit() const;
};

struct TrafficLightPhase {
  std::string color;  ///< red, redYellow, green, yellow, inactive
  int duration = 0;   ///< [steps]
};

struct TrafficLight {
  int id = 0;
  int line = 0;
  std::vector<TrafficLightPhase> cycle;
  int time_offset = 0;
  std::string direction = "all";
  bool active = true;
  /// The colour at step k: phase (k − offset) mod Σ durations, non-negative modulo.
  std::string color_at(int step) const;
  /// Steps from `step` until the light next shows red (0 if red now; −1 if it never does).
  int steps_until_red(int step) const;
};

struct Obstacle {
  int id = 0;
  int line = 0;
  bool is_static = false;
  std::string type;    ///< car, truck, pedestrian, ..., parkedVehicle, ...
  Shape shape;         ///< in the obstacle's own frame
  /// states[0] is the initial state; then the trajectory, one state per step (consecutive).
  std::vector<CrState> states;
  int first_step() const { return states.front().time; }
  int last_step() const { return states.back().time; }
};

struct GoalState {
  Interval time;                   ///< steps, inclusive
  std::optional<Interval> velocity, orientation;
  Shape position_shapes;           ///< world frame; empty: no shape
  std::vector<int> position_lanelets;
  bool has_position() const { return !position_shapes.empty() || !position_lanelets.empty(); }
};

struct PlanningProblem {
  int id = 0;
  int line = 0;
  CrState initial;
  std::vector<GoalState> goals;  ///< any one suffices
};

struct Scenario {
  std::string file;
  std::string benchmark_id;
  std::string version;
  std::string country;   ///< ISO 3166-1 alpha-3 of the benchmark id (ZAM: fictitious)
  double dt = 0.1;       ///< timeStepSize [s]
  std::vector<CrLanelet> lanelets;
  std::vector<TrafficSign> signs;
  std::vector<TrafficLight> lights;
  int intersections = 0;
  std::vector<Obstacle> obstacles;  ///< dynamic and static
  std::vector<PlanningProblem> problems;
  std::vector<std::string> warnings;  ///< "file:line: ..." of what was accepted with a warning

  const CrLanelet& lanelet(int id) const;
  const CrLanelet* find_lanelet(int id) const;
  const TrafficSign* find_sign(int id) const;
  const TrafficLight* find_light(int id) const;
  const Obstacle* find_obstacle(int id) const;
  /// The last step any obstacle is recorded at (0 without dynamic obstacles).
  int last_recorded_step() const;
};

}  // namespace mpcb::commonroad

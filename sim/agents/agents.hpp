#pragma once
/// The other road users. All are non-reactive: their motion is a fixed function of time.
///  - vehicles drive along a path (their lane's centre line, at a lateral offset) at constant
///    speed, or with scheduled speed changes (hard braking, scenario key `erratic`), footprint
///    4.5 × 1.8 m rectangle;
///  - pedestrians stand at their start point until their start time, then walk in a straight line
///    at constant speed; optionally they stop once, after walking `stop_after` metres, for
///    `stop_duration` seconds (TI), then go on or turn back; footprint a circle of radius 0.3 m;
///  - obstacles are static 1.5 × 1.5 m squares;
///  - recorded road users (CommonRoad files) replay their recorded states and exist only between
///    their first and last recorded time.

#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "builder/observation.hpp"
#include "sim/agents/collision.hpp"
#include "sim/road/reference_path.hpp"

namespace mpcb::sim {

using builder::AgentKind;

/// Pose and world velocity of an agent's centre.
struct AgentState {
  Vec2 position = Vec2::Zero();
  double yaw = 0.0;
  Vec2 velocity = Vec2::Zero();
  double speed() const { return velocity.norm(); }
};

/// From time `start`, the speed changes at |acceleration| towards `target` until it reaches it;
/// a later change takes over from wherever the earlier one got to.
struct SpeedChange {
  double start = 0.0;         ///< [s]
  double acceleration = 0.0;  ///< [m/s²] magnitude
  double target = 0.0;        ///< [m/s], ≥ 0
};

struct PathMotion {
  std::shared_ptr<const ReferencePath> path;
  double s0 = 0.0;      ///< arc length of the centre at t = 0
  double d = 0.0;       ///< lateral offset from the path
  double speed = 0.0;   ///< [m/s] at t = 0, kept unless speed_changes say otherwise
  std::vector<SpeedChange> speed_changes;  ///< sorted by start; empty: constant speed
  /// Arc length travelled since t = 0 and the speed at t ≥ 0.
  std::pair<double, double> travelled(double t) const;
};

struct WalkMotion {
  Vec2 start = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();  ///< unit vector
  double speed = 0.0;
  double start_time = 0.0;
  double stop_after = -1.0;        ///< walked distance where it stops; < 0: never stops
  double stop_duration = 0.0;
  bool turn_back = false;          ///< after the stop it walks back the way it came (and on)
};

struct StaticPose {
  Vec2 position = Vec2::Zero();
  double yaw = 0.0;
};

/// A recorded trajectory: the state at t0 + k·dt for k = 0 … n − 1. Between samples the position
/// is interpolated linearly and the yaw along the shorter arc; the speed is the recorded one
/// (along the heading), interpolated. Outside [t0, t0 + (n − 1)·dt] the agent does not exist
/// (Agent::present_at); its state there is held at the nearest end.
struct RecordedMotion {
  double t0 = 0.0, dt = 0.1;
  std::vector<Vec2> positions;
  std::vector<double> yaws;    ///< as recorded (not wrapped)
  std::vector<double> speeds;  ///< along the heading [m/s]
  double t_last() const { return t0 + static_cast<double>(positions.size() - 1) * dt; }
};

using Footprint = std::variant<OrientedBox, Circle>;

struct Agent {
  int id = 0;
  AgentKind kind = AgentKind::kVehicle;
  double length = 4.5, width = 1.8;  ///< a pedestrian: length = width = 2 r
  std::variant<PathMotion, WalkMotion, StaticPose, RecordedMotion> motion;
  int lane = -1;                     ///< spawn lane index of the scenario (-1: none)

  /// Whether the agent exists at time t (always, except a recorded one outside its record).
  bool present_at(double t) const;

  AgentState state_at(double t) const;
  Footprint footprint_at(double t) const;
  /// "vehicle/3", "pedestrian/5", "obstacle/1": used in failure reasons and logs.
  std::string name() const;
};

const char* to_string(AgentKind kind);

Footprint footprint_of(const Agent& agent, const AgentState& state);
bool overlaps(const OrientedBox& box, const Footprint& f);
bool overlaps(const Footprint& a, const Footprint& b);

/// Factories with the scenario footprints.
Agent make_vehicle(int id, std::shared_ptr<const ReferencePath> path, double s0, double speed,
                   double d = 0.0, double length = 4.5, double width = 1.8);
Agent make_pedestrian(int id, const WalkMotion& walk, double radius = 0.3);
Agent make_obstacle(int id, const Vec2& position, double yaw = 0.0, double size = 1.5);

}  // namespace mpcb::sim

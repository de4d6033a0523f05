#pragma once
/// Configuration of the primitive library: horizon, vehicle, limits, footprints and the weights,
/// limits and safety distances of every primitive. A plain struct whose defaults are exactly
/// config/default.yaml (a test keeps the two equal); every key is documented there.
///
/// Loading is strict (config_io/strict_yaml.hpp): every key of the primitives' sections must be
/// known, have the right type and a valid value, and every key must be present (a configuration is
/// a complete copy of default.yaml, changed). Any violation throws std::invalid_argument
/// "<file>:<line>:<column>: key '<a.b.c>': <what>". The file holds the sections of other parts too
/// (solver, aggregator, …); the whole file, and the set of its sections, is read by
/// sim::load_configuration (sim/batch/configuration.hpp).

#include <span>
#include <string>
#include <string_view>

#include "ocp/problem.hpp"

namespace mpcb::config_io {
class Fields;
}

namespace mpcb::primitives {

/// The ego vehicle of docs/scenarios.md, "Common rules".
struct VehicleConfig {
  double length = 4.5, width = 1.8;
  double wheelbase = 2.7, l_f = 1.2, l_r = 1.5;       ///< l_f + l_r = wheelbase
  double front_overhang = 1.05, rear_overhang = 0.75;  ///< axle to bumper: the CG is the footprint centre
  double mass = 1500.0, yaw_inertia = 2250.0;
  double cornering_stiffness_front = 80000.0, cornering_stiffness_rear = 80000.0;
  /// Centre of gravity to front / rear bumper.
  double cg_to_front() const { return l_f + front_overhang; }
  double cg_to_rear() const { return l_r + rear_overhang; }
  bool operator==(const VehicleConfig&) const = default;
};

/// Physical limits. Table I's g uses delta_*, a_* and y_*; ddelta_max and jerk_max are the plant's
/// input saturation, kept here for the solver (no primitive of Table I constrains the inputs).
struct LimitsConfig {
  double delta_min = -0.6, delta_max = 0.6;
  double ddelta_max = 1.0;
  double a_min = -8.0, a_max = 3.0;
  double jerk_max = 15.0;
  /// The friction circle of CS, ACC and Stop: (a_lat² + a²) ≤ (grip_use μ̂ g)², a_lat = v² tan δ / L
  /// (μ̂ observed, else 1). Not in Table I: without it a plan on a wet road asks for more than the
  /// tyres give (a swerve at 20 m/s with braking), and the vehicle does not follow it.
  double grip_use = 1.0;
  double y_min = -5.0, y_max = 5.0;  ///< default road edges of the footprint rows; set per cycle
  /// The builder sets y_min / y_max this far inside the observed road edges: the barrier is soft
  /// (a plan may lean a few centimetres into a bound) and the plant is not the model [m].
  double road_margin = 0.15;
  bool operator==(const LimitsConfig&) const = default;
};

struct ReferenceLineConfig {
  double curvature_smoothing = 0.5;  ///< width of the logistic steps of κ(s) [m]
  bool operator==(const ReferenceLineConfig&) const = default;
};

struct FootprintConfig {
  int ego_circles = 3;      ///< circles covering the ego along its length (1..4)
  int vehicle_circles = 3;  ///< circles covering another vehicle (1..4)
  bool operator==(const FootprintConfig&) const = default;
};

struct KbmConfig {
  double lag_time = 0.05;  ///< time constant of vy, r towards their kinematic values [s]
  bool operator==(const KbmConfig&) const = default;
};

struct DbmConfig {
  double speed_floor = 1.0;        ///< smooth floor of v in the slip angles [m/s]
  double speed_floor_width = 0.2;  ///< softness of that floor [m/s]
  bool operator==(const DbmConfig&) const = default;
};

struct LaneKeepConfig {
  double q_y = 1.0, q_y_dot = 0.7, q_theta = 2.0, q_theta_dot = 0.5, q_delta = 1.0, q_delta_dot = 1.0;
  bool operator==(const LaneKeepConfig&) const = default;
};

struct AvoidConfig {
  double q_y_dot = 0.7, q_theta = 2.0, q_theta_dot = 0.5, q_delta = 1.0, q_delta_dot = 1.0;
  /// q_y towards the passing lane's centre once a side is chosen (the builder writes it then;
  /// the primitive's own default is 0: Table I's Avoid has no lateral reference).
  double q_y_pass = 0.3;
  double obstacle_size = 1.5;  ///< side of the square obstacle [m]
  double margin = 0.5;         ///< d_safe^av = r_ego + r_obstacle + margin [m]
  bool operator==(const AvoidConfig&) const = default;
};

struct LaneChangeConfig {
  double q_y = 1.0, q_y_dot = 1.5, q_theta = 2.0, q_theta_dot = 0.5, q_delta = 1.0, q_delta_dot = 1.0;
  double d_safe = 10.0;  ///< d_safe^lc, longitudinal distance to the target-lane vehicle [m]
  /// The d_safe row holds where |y − y_ref| < gate_offset, blended over gate_width [m]
  /// (primitives/lateral.cpp): 3.0 with 3.5 m lanes, the ego's near edge crossing the line at 2.65.
  double gate_offset = 3.0, gate_width = 0.25;
  bool operator==(const LaneChangeConfig&) const = default;
};

struct ConstantSpeedConfig {
  double q_v = 1.0, q_a = 0.5, q_jerk = 0.1;
  bool operator==(const ConstantSpeedConfig&) const = default;
};

struct AccConfig {
  double q_gap = 0.1, q_a = 0.5, q_jerk = 0.1;
  double d_acc = 20.0;        ///< default target gap (bumper to bumper) [m]
  double d_safe = 5.0;        ///< d_safe^acc, smallest gap (bumper to bumper) [m]
  double lead_length = 4.5;   ///< default length of the lead vehicle [m]
  bool operator==(const AccConfig&) const = default;
};

struct StopConfig {
  double q_x = 0.5, q_v = 1.0, q_a = 0.5, q_jerk = 0.1;
  double target_gap = 0.15;  ///< the front bumper aims at x_stop − target_gap [m]
  double d_safe = 0.1;      ///< the front bumper stays d_safe before x_stop [m]
  bool operator==(const StopConfig&) const = default;
};

/// Table I's {‖v‖²}_Q of PED and CV, scaled by proximity: q · v² · σ((range − d) / width).
struct SpeedCostConfig {
  double q = 0.5;
  double range = 15.0;  ///< distance at which the weight is half [m]
  double width = 3.0;   ///< logistic width of the fade-out [m]
  bool operator==(const SpeedCostConfig&) const = default;
};

struct PedConfig {
  double radius = 0.3;  ///< default pedestrian radius [m]
  double margin = 0.5;  ///< d_safe^ped = r_ego + radius + margin [m]
  SpeedCostConfig speed{0.1, 15.0, 3.0};  ///< light: a crawling ego is walked into (docs/tuning.md)
  bool operator==(const PedConfig&) const = default;
};

struct VehicleAgentConfig {
  double length = 4.5, width = 1.8;  ///< default footprint of the other vehicle [m]
  double margin = 0.5;               ///< d_safe = r_ego + r_other + margin, per circle pair [m]
  bool operator==(const VehicleAgentConfig&) const = default;
};

struct PvConfig : VehicleAgentConfig {
  /// The vehicle's observed braking (AgentObservation::acceleration below −0.5 m/s²) goes on
  /// to a standstill over the horizon; false: constant velocity (Table I).
  bool predict_braking = true;
  bool operator==(const PvConfig&) const = default;
};

struct CvConfig : VehicleAgentConfig {
  SpeedCostConfig speed{0.5, 20.0, 4.0};
  bool operator==(const CvConfig&) const = default;
};

struct CostConfig {
  /// φ(x_N) = terminal_scale · Δτ · (state part of the stage cost at x_N). 1 is Table I's J_N,
  /// one more stage; larger values weight the end of the horizon.
  double terminal_scale = 1.0;
  bool operator==(const CostConfig&) const = default;
};

struct Config {
  std::string source = "<defaults>";  ///< file the values came from, for messages
  ocp::Horizon horizon{300, 0.01};
  VehicleConfig vehicle{};
  LimitsConfig limits{};
  ReferenceLineConfig reference_line{};
  FootprintConfig footprint{};
  CostConfig cost{};
  KbmConfig kbm{};
  DbmConfig dbm{};
  LaneKeepConfig lk{};
  AvoidConfig avoid{};
  LaneChangeConfig lc{};
  ConstantSpeedConfig cs{};
  AccConfig acc{};
  StopConfig stop{};
  PedConfig ped{};
  PvConfig pv{};
  CvConfig cv{};

  /// Same values (the source is not compared).
  bool operator==(const Config& o) const;
};

/// The primitives' top-level sections of the configuration (horizon, vehicle, limits,
/// reference_line, footprint, cost, primitives) and their checks, for reading and listing.
void describe(config_io::Fields& fields, Config& config);

/// Reads the primitives' sections of a configuration file (see config/default.yaml); other
/// top-level sections are not read nor checked here. Throws std::invalid_argument naming the file,
/// line and key on any error.
Config load_config(const std::string& path);
/// The same from YAML text; `source` names it in messages.
Config parse_config(const std::string& yaml_text, const std::string& source);

/// Names of the primitives a configuration has a section for ("kbm", "dbm", "lk", …).
std::span<const std::string_view> known_primitive_sections();

}  // namespace mpcb::primitives

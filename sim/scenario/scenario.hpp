#pragma once
/// The four benchmark scenarios of docs/scenarios.md as plain structs. Every default below is a
/// number of that document (the specification's, or where it leaves a choice, the one listed in
/// its "Interpretations" section); scenarios/*.yaml repeat them key by key. Distances
/// "ahead"/"behind" are between the centres of the ego and the agent along the road unless the
/// key says otherwise: a gap is bumper to bumper, AL's target_rear_offset rear bumper to rear
/// bumper, TI's ego_front_gap the ego's front bumper to the junction box.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "builder/observation.hpp"
#include "sim/drive/plant.hpp"

namespace mpcb::sim {

enum class ScenarioKind { kAL, kOA, kTI, kSD };
const char* to_string(ScenarioKind kind);

/// A closed interval [min, max] drawn from uniformly.
struct Range {
  double min = 0.0, max = 0.0;
  bool operator==(const Range&) const = default;
};
struct IntRange {
  int min = 0, max = 0;
  bool operator==(const IntRange&) const = default;
};

struct SimulationSettings {
  double control_period = 0.01;      ///< [s] the MPC runs every period
  double plant_step = 0.001;         ///< [s] RK4 step of the plant; divides the period
  double observation_radius = 80.0;  ///< [m] agents within this distance of the ego centre
  int prediction_log_every = 10;     ///< log predicted trajectories every n cycles (0: never)
  /// Perception's prediction of who occupies a conflict zone (constant velocity, sampled every
  /// occupancy_step up to occupancy_horizon; footprints grown by occupancy_margin).
  double occupancy_horizon = 10.0;   ///< [s]
  double occupancy_step = 0.1;       ///< [s]
  double occupancy_margin = 0.5;     ///< [m]
  /// The controller observes the road's friction (ego_vehicle.friction, as a vehicle's friction
  /// estimate) and cuts its acceleration limits to it; false: it is not told, and plans with its
  /// configured limits.
  bool observe_friction = true;
  bool operator==(const SimulationSettings&) const = default;
};

struct AgentDimensions {
  double vehicle_length = 4.5, vehicle_width = 1.8;
  double pedestrian_radius = 0.3;
  double obstacle_size = 1.5;
  bool operator==(const AgentDimensions&) const = default;
};

struct SpawnSettings {
  double min_vehicle_gap = 10.0;  ///< [m] bumper to bumper, between vehicles of one lane
  int max_attempts = 1000;        ///< draws per agent before spawning fails
  bool operator==(const SpawnSettings&) const = default;
};

/// Road users that do not keep their motion (beyond the paper's scenarios; all off by default):
/// vehicles that brake hard once and later resume, pedestrians that stop and turn back. Drawn
/// from a random stream of their own, so a probability of 0 leaves every other draw unchanged.
struct ErraticSettings {
  double braking_probability = 0.0;    ///< per moving vehicle
  Range braking_time{5.0, 20.0};       ///< [s] when it starts braking
  Range braking_deceleration{4.0, 8.0};  ///< [m/s²]
  Range braking_to_speed{0.0, 3.0};    ///< [m/s] down to this (capped at its speed)
  Range braking_hold{1.0, 4.0};        ///< [s] at that speed, then back to its speed at
  double resume_acceleration = 1.5;    ///< [m/s²]
  double turn_back_probability = 0.0;  ///< per walking pedestrian that does not already pause
  Range turn_back_after{1.0, 4.0};     ///< [m] walked before it stops
  Range turn_back_pause{0.0, 2.0};     ///< [s] standing, then it walks back the way it came
  bool operator==(const ErraticSettings&) const = default;
};

/// AL: adaptive cruise control, then lane change. Straight road along +X, lane 0 leftmost.
struct AlSettings {
  int lanes = 2;
  double lane_width = 3.5, road_length = 800.0;
  int ego_lane = 0;
  double ego_s = 100.0, ego_speed = 18.0;
  Range lead_gap{25.0, 40.0}, lead_speed{13.0, 16.0};
  int target_lane = 1;
  IntRange target_count{2, 5};
  Range target_rear_offset{-60.0, 120.0};  ///< their rear bumper − the ego's rear bumper
  Range target_speed{16.0, 23.0};
  IntRange behind_count{0, 2};
  Range behind_gap{20.0, 60.0}, behind_speed{15.0, 18.0};
  double switch_time = 5.0;        ///< lane keep + ACC before, lane change + CS from then on
  double acc_gap = 20.0;           ///< d_acc
  double acc_speed = 18.0;         ///< v_ref sent with ACC (the set speed of the cruise control)
  double lane_change_speed = 22.0;
  double end_time = 30.0;
  double lateral_tolerance = 0.5, heading_tolerance = 0.05;
  bool operator==(const AlSettings&) const = default;
};

/// OA: static obstacles in the middle lane among parallel traffic.
struct OaSettings {
  int lanes = 3;
  double lane_width = 3.5, road_length = 600.0;
  int ego_lane = 1;
  double ego_s = 50.0, ego_speed = 15.0;
  IntRange obstacle_count{1, 3};
  Range first_obstacle{60.0, 120.0}, obstacle_spacing{60.0, 120.0};
  Range obstacle_lateral{-0.5, 0.5};
  double extra_probability = 0.3;
  Range extra_distance{40.0, 200.0};
  IntRange parallel_count{2, 6};
  Range parallel_offset{-40.0, 150.0}, parallel_speed{12.0, 18.0};
  double cruise_speed = 15.0;
  double avoid_trigger = 50.0;  ///< avoid when the obstacle's near face is closer to the front bumper
  double avoid_release = 10.0;  ///< until its far face is this far behind the rear bumper
  double end_beyond_last = 20.0;
  double time_limit = 45.0;
  bool operator==(const OaSettings&) const = default;
};

/// TI: right turn at an unsignalised intersection (left-hand traffic), junction box at the origin.
struct TiSettings {
  double lane_width = 3.5, junction_size = 7.0, arm_length = 80.0;
  double turn_radius = 5.25;        ///< ≤ junction_size/2 + lane_width/2 (then straight pieces)
  double ego_front_gap = 40.0;      ///< front bumper to the junction box at t = 0
  double ego_speed = 8.0;
  double speed_near = 5.0, speed_far = 8.0, near_distance = 20.0;
  IntRange crossing_count{1, 3};
  Range crossing_speed{9.0, 12.0};
  Range crossing_arrival{1.0, 12.0};  ///< front bumper reaches the junction box
  double crossing_separation = 2.5;   ///< [s] between arrivals
  IntRange pedestrian_count{0, 4};
  double crosswalk_distance = 3.0;    ///< box edge to the crosswalk's centre line
  double crosswalk_width = 3.0;
  Range pedestrian_speed{0.8, 1.5};
  Range pedestrian_start{0.0, 10.0};
  double stop_probability = 0.2;
  Range stop_duration{3.0, 8.0};
  double exit_distance = 30.0;        ///< rear bumper this far into the exit arm ends the drive
  double time_limit = 40.0;
  bool operator==(const TiSettings&) const = default;
};

/// SD: shared road with pedestrians, stop at a stop line.
struct SdSettings {
  double road_width = 6.0, road_length = 160.0, stop_line = 130.0;
  double ego_s = 5.0, ego_speed = 5.0;
  IntRange pedestrian_count{2, 6};
  double crossing_probability = 0.6;
  Range pedestrian_speed{0.5, 1.5};
  Range pedestrian_start{0.0, 20.0};
  Range pedestrian_position{20.0, 125.0};
  Range edge_distance{0.5, 2.5};
  double cruise_speed = 5.0;
  double stop_trigger = 30.0;       ///< stop command when the stop line is closer to the front bumper
  double stop_window = 1.0;         ///< front bumper within this before the stop line
  double standstill_speed = 0.05, standstill_time = 1.0;
  double time_limit = 60.0;
  bool operator==(const SdSettings&) const = default;
};

struct Scenario {
  std::string name = "AL";  ///< the file's `name`, used in logs and reports
  ScenarioKind kind = ScenarioKind::kAL;
  SimulationSettings simulation;
  VehicleParams ego_vehicle;
  AgentDimensions agents;
  SpawnSettings spawn;
  ErraticSettings erratic;
  std::variant<AlSettings, OaSettings, TiSettings, SdSettings> settings;
  /// Zones along the ego's reference line (s, d of that line) that the simulator itself does not
  /// interpret: the observation carries those within observation_radius, for user primitives
  /// and their rules (a speed limit, road works). The four benchmark scenarios have none.
  std::vector<builder::RoadZone> zones;
  /// What the scenario is, as 16 hex digits: the hash of every setting's dotted key and value as
  /// read (defaults included), so two files that differ only in layout or comments have the same
  /// hash. Set by the parser (sim/scenario/scenario_parser.hpp); empty for a scenario made in code.
  std::string definition_hash;

  double time_limit() const;
  const AlSettings& al() const { return std::get<AlSettings>(settings); }
  const OaSettings& oa() const { return std::get<OaSettings>(settings); }
  const TiSettings& ti() const { return std::get<TiSettings>(settings); }
  const SdSettings& sd() const { return std::get<SdSettings>(settings); }
};

/// The scenario with every default of docs/scenarios.md.
Scenario default_scenario(ScenarioKind kind);

/// Why `name` cannot name a scenario, "" when it can. A name is part of file names
/// (DIR/drives/<name>_<seed>.json), so it is 1 to 64 of A-Z a-z 0-9 _ - . and does not start
/// with '.': nothing a name says can lead outside the results directory.
std::string scenario_name_problem(const std::string& name);

}  // namespace mpcb::sim

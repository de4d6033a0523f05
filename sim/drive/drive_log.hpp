#pragma once
/// Per-drive log for replay and reports: the map, the agents, and per control cycle the ego and
/// agent states, the task command, the inputs and the controller's diagnostics; predicted
/// trajectories at a decimated rate. Serialised to JSON (format in docs/simulator.md).

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "builder/task_command.hpp"
#include "sim/agents/agents.hpp"
#include "sim/drive/controller.hpp"
#include "sim/drive/plant.hpp"
#include "sim/drive/world.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

struct AgentInfo {
  int id = 0;
  AgentKind kind = AgentKind::kVehicle;
  double length = 0.0, width = 0.0;
};

struct CycleRecord {
  double time = 0.0;
  PlantState ego;                  ///< at the start of the cycle (what was observed)
  std::vector<AgentState> agents;  ///< in the order of DriveLog::agents
  builder::TaskCommand task;
  double ddelta = 0.0, da = 0.0;        ///< controller output
  double delta_cmd = 0.0, a_cmd = 0.0;  ///< command handed to the plant
  ControlStatus status = ControlStatus::kOk;
  const char* fallback = "";       ///< ControlOutput::fallback (a static name)
  std::string primitive_set;
  int state_dimension = 0;
  double build_time = 0.0, solve_time = 0.0, residual = 0.0;
  int evaluations = 0;  ///< the solver's work in the cycle
};

struct PredictionRecord {
  double time = 0.0;
  double dt = 0.0;
  std::vector<PredictedTrajectory> trajectories;  ///< Frenet, as the controller returned them
  std::vector<Polyline> world;                    ///< the same in world coordinates
};

struct DriveLog {
  std::string scenario;
  ScenarioKind kind = ScenarioKind::kAL;
  std::uint64_t seed = 0;
  double control_period = 0.01;
  std::vector<Polygon> road;   ///< drivable surfaces (lanelets, junction box)
  Polyline ego_path;           ///< the ego's reference path, sampled every 0.5 m
  std::vector<AgentInfo> agents;
  std::vector<CycleRecord> cycles;
  std::vector<PredictionRecord> predictions;
  PlantState final_ego;
  bool success = false;
  std::string reason;
  double end_time = 0.0;
  double engage_time = 0.0;  ///< [s] the controller's cold start, before the clock started
};

/// Appends the cycle the controller just ran in `world`: the observed states, the task, its
/// output and the commands handed to the plant; and for cycle numbers (from 0) divisible by
/// `prediction_every` (> 0) its predicted trajectories, in the Frenet frame and on the world's ego
/// path.
void record_cycle(DriveLog& log, const World& world, const builder::TaskCommand& task,
                  const ControlOutput& out, double delta_cmd, double a_cmd, int prediction_every,
                  long cycle);

nlohmann::json to_json(const DriveLog& log);
void write_json(const DriveLog& log, const std::string& path);

}  // namespace mpcb::sim

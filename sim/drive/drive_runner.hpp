#pragma once
/// One closed-loop drive: spawn the world of `seed`, then every control period observe, ask the
/// task script for the command and the controller for the input, apply
/// δ_cmd = δ + δ̇·T, a_cmd = a + ȧ·T to the plant and integrate it (RK4, plant_step), checking
/// the end conditions after every plant step (sim/scenario/success.hpp). The drive ends with success or
/// with one of "collision:<kind>/<id>", "off_road", "timeout", "solver_failure" (the controller
/// threw a std::exception in engage or step, returned ControlStatus::kFailed, or returned or
/// caused a NaN/Inf). Every other exception propagates to the caller: SpawnError from spawning
/// the world, those of the observation, the task script or the plant, and whatever the controller
/// throws that is not a std::exception.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "sim/drive/controller.hpp"
#include "sim/drive/drive_log.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

struct DriveOptions {
  bool record_log = true;
  /// Called after every control cycle with the simulated time [s]; returning false abandons the
  /// drive (run_drive throws DriveAbandoned). For progress displays and for stopping a batch
  /// without waiting for a long drive to end.
  std::function<bool(double)> on_cycle;
};

/// Thrown by run_drive when DriveOptions::on_cycle asked to abandon the drive: it has no outcome.
struct DriveAbandoned : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DriveResult {
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;   ///< "" on success
  int agent_id = -1;    ///< the agent of a collision
  std::string message;  ///< details (solver failure message, …)
  double end_time = 0.0;
  int cycles = 0;
  double engage_time = 0.0;  ///< [s] the controller's cold start before the clock started
  DriveLog log;         ///< empty unless options.record_log
};

DriveResult run_drive(const Scenario& scenario, std::uint64_t seed, Controller& controller);
DriveResult run_drive(const Scenario& scenario, std::uint64_t seed, Controller& controller,
                      const DriveOptions& options);

}  // namespace mpcb::sim

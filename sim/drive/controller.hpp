#pragma once
/// The controller the drive runner closes the loop with: every control period it receives the
/// observation and the task command and returns the input (δ̇, ȧ) — the MPC Builder, or a simple
/// controller in tests. The runner applies δ_cmd = δ_observed + δ̇·T and a_cmd = a_observed + ȧ·T.

#include <string>
#include <vector>

#include "builder/observation.hpp"
#include "builder/task_command.hpp"

namespace mpcb::sim {

/// kFailed ends the drive with "solver_failure"; kFallback (the plan was not trusted and the
/// minimal-risk manoeuvre applied instead) is logged and counted.
enum class ControlStatus { kOk, kFallback, kFailed };
const char* to_string(ControlStatus status);

/// A predicted trajectory of one state block (the ego's or an agent's), in the Frenet frame of
/// the observation's reference path, one point per prediction step.
struct PredictedTrajectory {
  std::string name;  ///< the block, e.g. "ego", "pv/7"
  std::vector<double> s, d;
};

struct ControlOutput {
  double ddelta = 0.0;  ///< δ̇ [rad/s]
  double da = 0.0;      ///< ȧ [m/s³]
  ControlStatus status = ControlStatus::kOk;
  std::string message;  ///< why, when not kOk
  /// The manoeuvre applied instead of the plan, when not kOk (a static name, e.g. "brake_in_lane";
  /// empty when the plan was applied or the controller has no named fallbacks).
  const char* fallback = "";
  double build_time = 0.0;  ///< [s] select + compose
  double solve_time = 0.0;  ///< [s]
  std::vector<PredictedTrajectory> predictions;  ///< optional
  double prediction_dt = 0.0;                    ///< [s] between prediction points
  std::string primitive_set;                     ///< e.g. "{DBM, LC, CS, PV×3}"
  int state_dimension = 0;
  double residual = 0.0;  ///< optimality residual ‖F‖ of the solver
  int evaluations = 0;    ///< the solver's work in the cycle (evaluations of every term)
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Called at the start of every drive (forget warm starts and caches of the last drive).
  virtual void reset() {}
  /// Called once per drive before its clock starts, with the first observation and task: the
  /// cold start a vehicle makes before it engages (C/GMRES's initialisation). Its time is not
  /// part of any control cycle; it is reported as the drive's engage time.
  virtual void engage(const builder::Observation& /*observation*/, const builder::TaskCommand& /*task*/) {}
  virtual ControlOutput step(const builder::Observation& observation,
                             const builder::TaskCommand& task) = 0;
};

}  // namespace mpcb::sim

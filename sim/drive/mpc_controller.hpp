#pragma once
/// The MPC Builder as the simulator's controller: every control period it composes and solves
/// the problem of the situation and returns (δ̇, ȧ), the predicted trajectories of every block,
/// the primitive set, the state dimension, timings and the residual.
///
/// A plan the builder does not trust (builder/plan_check.hpp: a failing solver, a residual too
/// large, a predicted intrusion) is not applied: the builder returns its minimal-risk manoeuvre
/// instead and the cycle is reported as kFallback, with the reason. Only when the fallback has
/// been applied for more than `max_fallback_cycles` consecutive cycles, or the input is not
/// finite, is the cycle a failure (the drive ends with "solver_failure").

#include "builder/mpc_builder.hpp"
#include "sim/drive/controller.hpp"

namespace mpcb::sim {

struct MpcControllerSettings {
  builder::MpcBuilderSettings builder;
  int max_fallback_cycles = 500;  ///< consecutive cycles on the fallback tolerated (5 s at 100 Hz)
  int prediction_stride = 10;     ///< stages between returned prediction points
};

class MpcController final : public Controller {
 public:
  explicit MpcController(MpcControllerSettings settings);
  // Its builder holds references into itself (pool, cached problems, solver).
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;
  void reset() override;
  void engage(const builder::Observation& observation, const builder::TaskCommand& task) override;
  ControlOutput step(const builder::Observation& observation,
                     const builder::TaskCommand& task) override;

  builder::MpcBuilder& builder() { return builder_; }

 private:
  MpcControllerSettings settings_;
  builder::MpcBuilder builder_;
  int fallback_in_a_row_ = 0;
};

}  // namespace mpcb::sim

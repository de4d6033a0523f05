#include "sim/drive/mpc_controller.hpp"

#include <cmath>

namespace mpcb::sim {

MpcController::MpcController(MpcControllerSettings settings)
    : settings_(std::move(settings)), builder_(settings_.builder) {}

void MpcController::reset() {
  builder_.reset();
  fallback_in_a_row_ = 0;
}

void MpcController::engage(const builder::Observation& observation,
                           const builder::TaskCommand& task) {
  builder_.engage(observation, task);
}

ControlOutput MpcController::step(const builder::Observation& observation,
                                  const builder::TaskCommand& task) {
  const builder::StepResult& r = builder_.step(observation, task);
  ControlOutput out;
  out.ddelta = r.ddelta;
  out.da = r.da;
  out.build_time = r.build_ms * 1e-3;
  out.solve_time = r.solve_ms * 1e-3;
  out.primitive_set = r.set_summary;
  out.state_dimension = r.state_dim;
  out.residual = r.residual;
  out.evaluations = r.evaluations;

  if (r.fallback != builder::FallbackKind::kNone) {
    ++fallback_in_a_row_;
    out.status = fallback_in_a_row_ > settings_.max_fallback_cycles ? ControlStatus::kFailed
                                                                    : ControlStatus::kFallback;
    out.fallback = builder::to_string(r.fallback);
    out.message = std::string(builder::to_string(r.fallback)) + " for " +
                  std::to_string(fallback_in_a_row_) + " cycle(s): " + r.fallback_reason;
  } else {
    fallback_in_a_row_ = 0;
  }
  if (!std::isfinite(out.ddelta) || !std::isfinite(out.da)) {
    out.status = ControlStatus::kFailed;
    out.message = "the solver returned a non-finite input";
    return out;
  }

  // Predicted (s, d) of every block, every prediction_stride stages.
  const auto z = builder_.trajectory();
  const int nz = builder_.stage_size();
  const int rows = static_cast<int>(z.size()) / std::max(nz, 1);
  const int stride = std::max(settings_.prediction_stride, 1);
  out.prediction_dt = stride * builder_.problem()->horizon().dt;
  for (const builder::PredictedBlock& b : r.blocks) {
    PredictedTrajectory t;
    t.name = b.track_id < 0 ? std::string("ego") : std::to_string(b.track_id);  // by track id, for the replay
    for (int k = 0; k < rows; k += stride) {
      const double* x = z.data() + static_cast<std::ptrdiff_t>(k) * nz + b.offset;
      t.s.push_back(x[0]);  // every block starts with its Frenet position (x = s, y = d)
      t.d.push_back(x[1]);
    }
    out.predictions.push_back(std::move(t));
  }
  return out;
}

}  // namespace mpcb::sim

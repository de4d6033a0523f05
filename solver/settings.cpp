#include "solver/settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpcb::solver {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("[mpcb::solver::Settings] " + what);
}
void positive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(std::string(name) + " must be positive and finite");
}
}  // namespace

void Settings::validate() const {
  if (steps < 1) fail("steps (N) must be at least 1");
  positive(dt, "dt");
  if (!(horizon_growth >= 0.0) || !std::isfinite(horizon_growth)) {
    fail("horizon_growth must be finite and non-negative");
  }
  positive(zeta, "zeta");
  positive(sampling_period, "sampling_period");
  if (kmax < 1) fail("kmax must be at least 1");
  positive(difference_step, "difference_step");
  if (difference_step >= 1e-2) fail("difference_step must be small (below 1e-2)");
  positive(barrier_weight, "barrier_weight");
  positive(barrier_relaxation, "barrier_relaxation");
  for (double b : input_bounds) {
    if (!(b > 0.0)) fail("input_bounds must be positive (infinity: unbounded)");
  }
  positive(newton_tolerance, "newton_tolerance");
  if (newton_max_iterations < 0) fail("newton_max_iterations must be non-negative");
  if (newton_kmax < 1) fail("newton_kmax must be at least 1");
  if (!(newton_forcing > 0.0 && newton_forcing < 1.0)) fail("newton_forcing must be in (0, 1)");
  if (switch_newton_iterations < 0) fail("switch_newton_iterations must be non-negative");
  positive(failure_residual, "failure_residual");
  if (!(newton_settled_residual >= 0.0)) fail("newton_settled_residual must be non-negative (0: off)");
  if (!(recovery_residual >= 0.0)) fail("recovery_residual must be non-negative (0: off)");
  if (recovery_newton_iterations < 0) fail("recovery_newton_iterations must be non-negative");
  if (!(restart_residual >= 0.0)) fail("restart_residual must be non-negative (0: off)");
  if (!(correction_residual >= 0.0)) fail("correction_residual must be non-negative (0: off)");
  if (restart_newton_iterations < 0) fail("restart_newton_iterations must be non-negative");
  if (threads < 1 || threads > 2) fail("threads must be 1 or 2");
  if (evaluation_budget < 0) fail("evaluation_budget must be non-negative (0: unbounded)");
  if (evaluation_budget > 0 && evaluation_budget < 2) {
    fail("evaluation_budget must be at least 2, the evaluations of one continuation step");
  }
}

}  // namespace mpcb::solver

#include "solver/settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace mpcb::solver {
namespace {

std::string message_of(const Settings& s) {
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Settings, DefaultsAreValid) { EXPECT_NO_THROW(Settings{}.validate()); }

TEST(Settings, EveryBadFieldIsNamed) {
  const std::pair<std::function<void(Settings&)>, std::string> cases[] = {
      {[](Settings& s) { s.steps = 0; }, "steps"},
      {[](Settings& s) { s.dt = 0.0; }, "dt"},
      {[](Settings& s) { s.dt = std::nan(""); }, "dt"},
      {[](Settings& s) { s.horizon_growth = -1.0; }, "horizon_growth"},
      {[](Settings& s) { s.zeta = -5.0; }, "zeta"},
      {[](Settings& s) { s.sampling_period = 0.0; }, "sampling_period"},
      {[](Settings& s) { s.kmax = 0; }, "kmax"},
      {[](Settings& s) { s.difference_step = 0.1; }, "difference_step"},
      {[](Settings& s) { s.barrier_weight = 0.0; }, "barrier_weight"},
      {[](Settings& s) { s.barrier_relaxation = -1.0; }, "barrier_relaxation"},
      {[](Settings& s) { s.newton_tolerance = 0.0; }, "newton_tolerance"},
      {[](Settings& s) { s.newton_kmax = 0; }, "newton_kmax"},
      {[](Settings& s) { s.newton_forcing = 1.0; }, "newton_forcing"},
      {[](Settings& s) { s.newton_forcing = 0.0; }, "newton_forcing"},
      {[](Settings& s) { s.switch_newton_iterations = -1; }, "switch_newton_iterations"},
      {[](Settings& s) { s.failure_residual = 0.0; }, "failure_residual"},
      {[](Settings& s) { s.newton_settled_residual = -1.0; }, "newton_settled_residual"},
      {[](Settings& s) { s.recovery_residual = -1.0; }, "recovery_residual"},
      {[](Settings& s) { s.recovery_newton_iterations = -1; }, "recovery_newton_iterations"},
      {[](Settings& s) { s.restart_residual = std::nan(""); }, "restart_residual"},
      {[](Settings& s) { s.correction_residual = -1.0; }, "correction_residual"},
      {[](Settings& s) { s.restart_newton_iterations = -1; }, "restart_newton_iterations"},
  };
  for (const auto& [mutate, field] : cases) {
    Settings s;
    mutate(s);
    const std::string m = message_of(s);
    EXPECT_NE(m.find("[mpcb::solver::Settings]"), std::string::npos) << field;
    EXPECT_NE(m.find(field), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace mpcb::solver

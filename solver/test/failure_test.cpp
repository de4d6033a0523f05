// A non-finite or exploding residual is reported as a failure and the fallback applied: the
// previous solution shifted by one stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "solver/cgmres.hpp"
#include "solver/reference/verify_problems.hpp"

namespace mpcb::solver {
namespace {

struct Fixture {
  verify::VerifyProblem vp = verify::bicycle_problem();
  ocp::Problem p{vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt}};
  CGMRES c{p, vp.settings};
  Fixture() { c.initialize(0.0, vp.x0); }
  std::vector<double> shifted() const {
    const auto U = c.solution();
    std::vector<double> out(U.begin() + p.nu(), U.end());
    out.insert(out.end(), U.end() - p.nu(), U.end());
    return out;
  }
};

TEST(Failure, NonFiniteResidualIsReportedAndThePreviousSolutionShifted) {
  Fixture f;
  f.c.update(0.0, f.vp.x0);
  const std::vector<double> expected = f.shifted();
  f.p.set_parameter(f.p.parameter_index("lane.y_ref"), std::numeric_limits<double>::quiet_NaN());
  const UpdateReport r = f.c.update(0.01, f.vp.x0);
  EXPECT_EQ(r.status, Status::kFailed);
  EXPECT_FALSE(std::isfinite(r.residual));
  const auto U = f.c.solution();
  ASSERT_EQ(U.size(), expected.size());
  for (std::size_t i = 0; i < U.size(); ++i) ASSERT_EQ(U[i], expected[i]) << i;
  // Repaired problem: the solver goes on from the fallback.
  f.p.set_parameter(f.p.parameter_index("lane.y_ref"), 0.0);
  EXPECT_EQ(f.c.update(0.02, f.vp.x0).status, Status::kOk);
}

TEST(Failure, ExplodingResidualIsReported) {
  Fixture f;
  std::vector<double> far = f.vp.x0;
  far[1] = 1e6;  // 1000 km off the lane: ‖F‖ far above failure_residual
  const std::vector<double> expected = f.shifted();
  const UpdateReport r = f.c.update(0.0, far);
  EXPECT_EQ(r.status, Status::kFailed);
  EXPECT_GT(r.residual, f.vp.settings.failure_residual);
  const auto U = f.c.solution();
  for (std::size_t i = 0; i < U.size(); ++i) ASSERT_EQ(U[i], expected[i]) << i;
  EXPECT_STREQ(to_string(r.status), "failed");
}

}  // namespace
}  // namespace mpcb::solver

namespace mpcb::solver {
namespace {

/// The bicycle verification problem, the state jumped 5 m off the lane (the continuation's ‖F‖
/// ≈ 1e5 after the jump); the residuals of three updates, with or without the restart.
std::array<double, 3> residuals_after_jump(double restart_residual, bool* restarted) {
  verify::VerifyProblem vp = verify::bicycle_problem();
  vp.settings.restart_residual = restart_residual;
  ocp::Problem p{vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt}};
  CGMRES c{p, vp.settings};
  c.initialize(0.0, vp.x0);
  std::vector<double> far = vp.x0;
  far[1] += 5.0;
  const UpdateReport first = c.update(0.0, far);
  *restarted = first.restarted;
  return {first.residual, c.update(0.01, far).residual, c.update(0.02, far).residual};
}

TEST(Restart, AJumpTheContinuationCannotFollowIsCutDownByTheRestart) {
  bool restarted = true;
  const std::array<double, 3> without = residuals_after_jump(0.0, &restarted);
  EXPECT_FALSE(restarted);
  const std::array<double, 3> with = residuals_after_jump(1e2, &restarted);
  EXPECT_TRUE(restarted);
  // At least halved at every update. (How much more depends on rounding in the Newton steps:
  // 0.02–0.11 of the unrestarted residual in the -O3 build, 0.2–0.4 at -O1 under the sanitizers.)
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT(with[k], 0.5 * without[k]) << "update " << k << ": without " << without[k]
                                         << ", with " << with[k];
  }
}

TEST(Restart, NeverPicksANonFiniteCandidate) {
  verify::VerifyProblem vp = verify::bicycle_problem();
  vp.settings.restart_residual = 1e2;
  ocp::Problem p{vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt}};
  CGMRES c{p, vp.settings};
  c.initialize(0.0, vp.x0);
  p.set_parameter(p.parameter_index("lane.y_ref"), std::numeric_limits<double>::quiet_NaN());
  const UpdateReport r = c.update(0.0, vp.x0);  // every candidate's cost is NaN
  EXPECT_TRUE(r.restarted);
  EXPECT_EQ(r.status, Status::kFailed);
  for (double u : c.solution()) ASSERT_TRUE(std::isfinite(u));
  p.set_parameter(p.parameter_index("lane.y_ref"), 0.0);
  EXPECT_EQ(c.update(0.01, vp.x0).status, Status::kOk);
}

}  // namespace
}  // namespace mpcb::solver

namespace mpcb::solver {
namespace {

/// The bicycle verification problem, the state jumped `jump` m off the lane (and held there);
/// the reports of five updates with the recovery's Newton iterations on (as in the builder),
/// the correction line-searched above `correction_residual` (0: never).
std::array<UpdateReport, 5> updates_after_jump(double jump, double correction_residual) {
  verify::VerifyProblem vp = verify::bicycle_problem();
  vp.settings.recovery_residual = 1e2;
  vp.settings.recovery_newton_iterations = 2;
  vp.settings.newton_forcing = 0.1;
  vp.settings.correction_residual = correction_residual;
  ocp::Problem p{vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt}};
  CGMRES c{p, vp.settings};
  c.initialize(0.0, vp.x0);
  std::vector<double> far = vp.x0;
  far[1] += jump;
  std::array<UpdateReport, 5> out{};
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = c.update(0.01 * static_cast<double>(k), far);
  return out;
}

TEST(Correction, FarFromTheOptimumTheLineSearchedCorrectionDoesNotDiverge) {
  // With ζΔt = 1 the correction −ζF is a full Newton step: 5, 10 and 20 m off the lane, five
  // updates took ‖F‖ from 10³–10⁴ to 5·10⁶–5·10⁸ (-O3 build). Line-searched above ‖F‖ = 100,
  // it stays below 10⁵ (5·10⁴ measured).
  double worst_blind = 0.0, worst_searched = 0.0;
  for (double jump : {5.0, 10.0, 20.0}) {
    const std::array<UpdateReport, 5> blind = updates_after_jump(jump, 0.0);
    const std::array<UpdateReport, 5> searched = updates_after_jump(jump, 1e2);
    bool cut = false;
    for (std::size_t k = 0; k < blind.size(); ++k) {
      worst_blind = std::max(worst_blind, blind[k].residual);
      worst_searched = std::max(worst_searched, searched[k].residual);
      EXPECT_LT(searched[k].residual, 1e5) << jump << " m off, update " << k;
      EXPECT_EQ(blind[k].correction, 1.0);
      cut = cut || searched[k].correction < 1.0;
    }
    EXPECT_TRUE(cut) << jump << " m off: the line search never cut the correction";
  }
  EXPECT_GT(worst_blind, 10.0 * worst_searched);
}

TEST(Correction, BelowTheThresholdTheStepIsUnchanged) {
  // 0.2 m off the lane ‖F‖ stays below 1000: bit for bit the updates without the line search.
  const std::array<UpdateReport, 5> plain = updates_after_jump(0.2, 0.0);
  const std::array<UpdateReport, 5> guarded = updates_after_jump(0.2, 1e3);
  for (std::size_t k = 0; k < plain.size(); ++k) {
    ASSERT_LT(plain[k].residual, 1e3) << k;
    EXPECT_EQ(guarded[k].residual, plain[k].residual) << k;
    EXPECT_EQ(guarded[k].correction, 1.0) << k;
    EXPECT_EQ(guarded[k].evaluations, plain[k].evaluations) << k;
  }
}

}  // namespace
}  // namespace mpcb::solver

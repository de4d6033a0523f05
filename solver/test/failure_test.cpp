// A non-finite or exploding residual is reported as a failure and the fallback applied: the
// previous solution shifted by one stage.
#include <gtest/gtest.h>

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

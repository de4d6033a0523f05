// A non-finite or exploding residual is reported as a failure and the fallback applied: the
// previous solution shifted by one stage.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/cgmres.hpp"
#include "solver/verify/verify_problems.hpp"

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

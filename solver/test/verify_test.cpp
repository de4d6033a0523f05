// The `make test` check of `mpcb verify`: every problem within the 1e-4 bar.
#include "solver/reference/verify.hpp"

#include <gtest/gtest.h>

namespace mpcb::solver::verify {
namespace {

TEST(Verify, CgmresMatchesTheReferenceOptimumOnEveryProblem) {
  const std::vector<VerifyResult> results = verify_all();
  ASSERT_GE(results.size(), 3u);
  double worst = 0;
  for (const VerifyResult& r : results) {
    EXPECT_TRUE(r.cgmres_converged) << r.name;
    EXPECT_EQ(r.ipopt_status, "Solve_Succeeded") << r.name;
    EXPECT_LT(r.rel_cost_gap, 1e-4) << r.name;
    EXPECT_LT(r.max_input_diff, 1e-4) << r.name;
    if (r.reference == "riccati") {
      EXPECT_LT(r.ipopt_rel_gap, 1e-6) << r.name;
    }
    worst = std::max(worst, r.rel_cost_gap);
  }
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace mpcb::solver::verify

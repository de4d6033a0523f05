#include "solver/relaxed_barrier.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mpcb::solver {
namespace {

TEST(RelaxedBarrier, IsTheLogBarrierAwayFromTheBoundary) {
  const RelaxedBarrier b(0.1, 0.05);
  for (double s : {0.05, 0.1, 1.0, 7.0}) {
    EXPECT_NEAR(b.value(-s), -0.1 * std::log(s), 1e-14);
    EXPECT_NEAR(b.slope(-s), 0.1 / s, 1e-14);
    EXPECT_NEAR(b.curvature(-s), 0.1 / (s * s), 1e-12);
  }
}

TEST(RelaxedBarrier, IsTwiceContinuouslyDifferentiableAtDelta) {
  const RelaxedBarrier b(0.3, 0.2);
  const double g = -0.2, e = 1e-9;
  EXPECT_NEAR(b.value(g - e), b.value(g + e), 1e-8);
  EXPECT_NEAR(b.slope(g - e), b.slope(g + e), 1e-7);
  EXPECT_NEAR(b.curvature(g - e), b.curvature(g + e), 1e-6);
}

TEST(RelaxedBarrier, IsFiniteAndSmoothWhenViolated) {
  const RelaxedBarrier b(0.1, 0.05);
  for (double g : {-0.04, 0.0, 0.5, 10.0}) {
    EXPECT_TRUE(std::isfinite(b.value(g)));
    EXPECT_GT(b.slope(g), 0.0);
    const double h = 1e-6;
    EXPECT_NEAR(b.slope(g), (b.value(g + h) - b.value(g - h)) / (2 * h), 1e-5 * (1 + b.slope(g)));
    EXPECT_NEAR(b.curvature(g), (b.slope(g + h) - b.slope(g - h)) / (2 * h), 1e-4 * (1 + b.curvature(g)));
  }
  // The penalty interface gives value and slope together; the slope-only one no value.
  double psi = 0, slope = 0;
  b(0.3, 0, psi, slope);
  EXPECT_DOUBLE_EQ(psi, b.value(0.3));
  EXPECT_DOUBLE_EQ(slope, b.slope(0.3));
  b.slope_only()(0.3, 0, psi, slope);
  EXPECT_EQ(psi, 0.0);
  EXPECT_DOUBLE_EQ(slope, b.slope(0.3));
}

}  // namespace
}  // namespace mpcb::solver

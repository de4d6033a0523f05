// κ(s) of the terms: the flat profile that detail::with_curvature hands to a term as a number
// is the value curvature() gives, and only where curvature() is constant to the last bit.
#include <gtest/gtest.h>

#include <array>

#include "primitives/detail/math.hpp"

namespace mpcb::primitives::detail {
namespace {

/// The curvature block of a profile with steps at s = 50 (κ 0 → 0.04) and 120 (→ −0.01).
std::array<double, kCurvatureParameters> two_steps() {
  std::array<double, kCurvatureParameters> p{};
  p[kCurvatureWidth] = 0.5;
  for (int i = 0; i < kMaxCurvatureSegments - 1; ++i) p[kCurvatureStarts + i] = 120.0;
  p[kCurvatureStarts] = 50.0;
  for (int i = 0; i < kMaxCurvatureSegments; ++i) p[kCurvatureValues + i] = -0.01;
  p[kCurvatureValues] = 0.0;
  p[kCurvatureValues + 1] = 0.04;
  return p;
}

using Lanes = ocp::DualLanes<1, ocp::kLanes>;

Lanes points(double first, double spacing) {
  Lanes s;
  for (int l = 0; l < ocp::kLanes; ++l) s.x[0][l] = first + spacing * l;
  return s;
}

TEST(Curvature, AFlatStretchIsTheProfilesValueToTheBit) {
  const auto p = two_steps();
  for (double s0 : {0.0, 29.0, 71.0, 98.0, 141.0, 500.0}) {
    const auto flat = flat_curvature(points(s0, 0.1), p.data());
    ASSERT_TRUE(flat.has_value()) << s0;
    for (int l = 0; l < ocp::kLanes; ++l) EXPECT_EQ(*flat, curvature(s0 + 0.1 * l, p.data())) << s0;
  }
  EXPECT_EQ(*flat_curvature(points(80.0, 0.1), p.data()), 0.04);
}

TEST(Curvature, NearAStepTheProfileIsNotFlat) {
  const auto p = two_steps();
  EXPECT_FALSE(flat_curvature(points(45.0, 0.1), p.data()).has_value());   // within 20 m of 50
  EXPECT_FALSE(flat_curvature(points(119.5, 0.1), p.data()).has_value());  // on the second step
  // The lanes straddle the point where the first step's σ becomes exact.
  EXPECT_FALSE(flat_curvature(points(69.7, 0.1), p.data()).has_value());
}

TEST(Curvature, WithCurvatureGivesTheTermTheSameKappaEitherWay) {
  const auto p = two_steps();
  for (double s0 : {10.0, 45.0, 80.0, 119.0}) {
    const Lanes s = points(s0, 0.2);
    const Lanes via = with_curvature(s, p.data(), [&](const auto& kappa) { return s * 0.0 + kappa; });
    const Lanes general = curvature(s, p.data());
    for (int l = 0; l < ocp::kLanes; ++l) {
      EXPECT_EQ(via.x[0][l], general.x[0][l]) << s0;
      EXPECT_EQ(via.x[1][l], general.x[1][l]) << s0;  // dκ/ds: exactly 0 where flat
    }
  }
}

TEST(Curvature, OnlyAZeroNumberIsStraight) {
  EXPECT_TRUE(straight(0.0));
  EXPECT_FALSE(straight(1e-300));
  EXPECT_FALSE(straight(Lanes(0.0)));  // of the states' type: not known to vanish
}

}  // namespace
}  // namespace mpcb::primitives::detail

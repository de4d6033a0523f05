#include <gtest/gtest.h>

#include <numbers>

#include "sim/agents/collision.hpp"

namespace mpcb::sim {
namespace {

constexpr double kPi = std::numbers::pi;

OrientedBox box(double x, double y, double yaw, double l, double w) {
  return {Vec2(x, y), yaw, l, w};
}

TEST(Collision, BoxesSeparatedOverlappingTouching) {
  const OrientedBox a = box(0, 0, 0, 4.5, 1.8);
  EXPECT_FALSE(overlaps(a, box(5.0, 0, 0, 4.5, 1.8)));   // gap 0.5
  EXPECT_TRUE(overlaps(a, box(4.0, 0, 0, 4.5, 1.8)));    // overlap 0.5
  EXPECT_FALSE(overlaps(a, box(4.5, 0, 0, 4.5, 1.8)));   // rear touches front
  EXPECT_FALSE(overlaps(a, box(0, 1.8, 0, 4.5, 1.8)));   // side by side, touching
  EXPECT_TRUE(overlaps(a, box(0, 1.79, 0, 4.5, 1.8)));
  EXPECT_NEAR(penetration(a, box(4.0, 0, 0, 4.5, 1.8)), 0.5, 1e-12);
}

TEST(Collision, RotatedBoxesUseAllFourAxes) {
  const OrientedBox a = box(0, 0, 0, 2, 2);
  // A square rotated 45°: its corner reaches √2 from its centre.
  const double r = std::sqrt(2.0);
  EXPECT_FALSE(overlaps(a, box(1 + r + 0.01, 0, kPi / 4, 2, 2)));
  EXPECT_TRUE(overlaps(a, box(1 + r - 0.01, 0, kPi / 4, 2, 2)));
  // Diagonal placement where the axis-aligned bounds overlap but the boxes do not: only the
  // rotated box's axes separate them.
  const OrientedBox thin = box(1.15, 1.15, -kPi / 4, 4.0, 0.2);
  EXPECT_FALSE(overlaps(a, thin));
  EXPECT_TRUE(overlaps(a, box(1.05, 1.05, -kPi / 4, 4.0, 0.2)));
  // Symmetric.
  EXPECT_EQ(overlaps(thin, a), overlaps(a, thin));
}

TEST(Collision, BoxAndCircle) {
  const OrientedBox a = box(0, 0, kPi / 2, 4.0, 2.0);  // long axis along Y
  EXPECT_TRUE(overlaps(a, Circle{Vec2(0, 0), 0.3}));    // inside
  EXPECT_FALSE(overlaps(a, Circle{Vec2(1.3, 0), 0.3})); // touching the long side (x = 1)
  EXPECT_TRUE(overlaps(a, Circle{Vec2(1.29, 0), 0.3}));
  EXPECT_FALSE(overlaps(a, Circle{Vec2(0, 2.31), 0.3}));
  // Near a corner (1, 2): the distance to the corner decides, not the bounds.
  EXPECT_FALSE(overlaps(a, Circle{Vec2(1.25, 2.25), 0.3}));  // distance 0.354
  EXPECT_TRUE(overlaps(a, Circle{Vec2(1.2, 2.2), 0.3}));     // distance 0.283
  EXPECT_NEAR(penetration(a, Circle{Vec2(1.2, 2.2), 0.3}), 0.3 - std::sqrt(0.08), 1e-12);
}

TEST(Collision, Circles) {
  EXPECT_FALSE(overlaps(Circle{Vec2(0, 0), 0.3}, Circle{Vec2(0.6, 0), 0.3}));  // touching
  EXPECT_TRUE(overlaps(Circle{Vec2(0, 0), 0.3}, Circle{Vec2(0.59, 0), 0.3}));
  EXPECT_FALSE(overlaps(Circle{Vec2(0, 0), 0.3}, Circle{Vec2(1, 1), 0.3}));
}

}  // namespace
}  // namespace mpcb::sim

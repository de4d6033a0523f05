#include <gtest/gtest.h>

#include <numbers>

#include "sim/road/drivable_area.hpp"
#include "sim/road/frenet.hpp"
#include "sim/road/reference_path.hpp"

namespace mpcb::sim {
namespace {

constexpr double kPi = std::numbers::pi;

/// The TI route sampled as a polyline: 80 m north at x = −1.75, a right quarter turn of radius
/// 5.25 about (3.5, −3.5), 80 m east at y = 1.75.
Polyline ti_centre(int arc_points = 31) {
  Polyline p{Vec2(-1.75, -83.5), Vec2(-1.75, -43.5), Vec2(-1.75, -3.5)};
  const Vec2 c(3.5, -3.5);
  for (int i = 1; i < arc_points; ++i) {
    const double phi = kPi - (kPi / 2) * i / (arc_points - 1);
    p.push_back(c + 5.25 * Vec2(std::cos(phi), std::sin(phi)));
  }
  p.push_back(Vec2(83.5, 1.75));
  return p;
}

TEST(ReferencePath, FitRecoversLinesAndTheExactArc) {
  const ReferencePath path = ReferencePath::fit(ti_centre());
  ASSERT_EQ(path.segments().size(), 3u);
  EXPECT_NEAR(path.segments()[0].kappa, 0.0, 1e-12);
  EXPECT_NEAR(path.segments()[1].kappa, -1.0 / 5.25, 1e-9);
  EXPECT_NEAR(path.segments()[2].kappa, 0.0, 1e-12);
  EXPECT_NEAR(path.length(), 80.0 + 0.5 * kPi * 5.25 + 80.0, 1e-9);
  EXPECT_NEAR(path.yaw(path.length()), 0.0, 1e-12);
  EXPECT_NEAR(path.yaw(0.0), kPi / 2, 1e-12);
  const Vec2 mid = path.point(80.0 + 0.25 * kPi * 5.25);
  EXPECT_NEAR((mid - Vec2(3.5, -3.5)).norm(), 5.25, 1e-9);
  const auto prof = path.curvature_profile();
  ASSERT_EQ(prof.kappa.size(), 3u);
  EXPECT_NEAR(prof.s_start[1], 80.0, 1e-9);
  EXPECT_NEAR(prof.s_start[2], 80.0 + 0.5 * kPi * 5.25, 1e-9);
}

TEST(ReferencePath, NoisyPolylineStillInterpolatesEveryVertex) {
  Polyline p;
  for (int i = 0; i < 20; ++i) p.push_back(Vec2(i, 0.3 * std::sin(0.7 * i)));
  const ReferencePath path = ReferencePath::fit(p, 1e-6);
  for (const Vec2& v : p) EXPECT_LT(path.project(v).distance, 1e-9);
}

TEST(Frenet, RoundTripOnTheTurnIsExact) {
  const ReferencePath path = ReferencePath::fit(ti_centre());
  double worst = 0.0;
  for (double s = 60.0; s < 110.0; s += 0.37) {
    for (double d = -1.75; d <= 1.75; d += 0.35) {
      const FrenetState f{s, d, 0.2, 4.0, -0.7};
      const WorldState2 w = to_world(path, f);
      const FrenetState g = to_frenet(path, w);
      worst = std::max({worst, std::abs(g.s - f.s), std::abs(g.d - f.d),
                        std::abs(g.heading - f.heading), std::abs(g.vs - f.vs),
                        std::abs(g.vd - f.vd)});
      const WorldState2 w2 = to_world(path, g);
      worst = std::max(worst, (w2.position - w.position).norm());
      worst = std::max(worst, (w2.velocity - w.velocity).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Frenet, VelocityOnTheArcScalesWithOffset) {
  const ReferencePath path = ReferencePath::fit(ti_centre());
  // On the inner side of a right turn (d < 0 with κ < 0: 1 − κd < 1), a point moving with
  // ṡ = 1 has world speed (1 − κd).
  const double s = 84.0, d = -1.0;
  const WorldState2 w = to_world(path, FrenetState{s, d, 0.0, 1.0, 0.0});
  EXPECT_NEAR(w.velocity.norm(), 1.0 - (1.0 / 5.25), 1e-12);
}

TEST(Frenet, ExtensionsBeyondTheEnds) {
  const ReferencePath path = ReferencePath::fit(ti_centre());
  const FrenetState before = to_frenet(path, WorldState2{Vec2(-1.0, -93.5), kPi / 2, Vec2::Zero()});
  EXPECT_NEAR(before.s, -10.0, 1e-12);
  EXPECT_NEAR(before.d, -0.75, 1e-12);
  const FrenetState after = to_frenet(path, WorldState2{Vec2(93.5, 2.75), 0.0, Vec2::Zero()});
  EXPECT_NEAR(after.s, path.length() + 10.0, 1e-9);
  EXPECT_NEAR(after.d, 1.0, 1e-9);
}

TEST(DrivableArea, UnionOfAdjacentSurfacesAndBox) {
  // Two lanes side by side and a box at the end.
  const Polygon lane0{{Vec2(0, 0), Vec2(100, 0), Vec2(100, 3.5), Vec2(0, 3.5)}};
  const Polygon lane1{{Vec2(0, -3.5), Vec2(100, -3.5), Vec2(100, 0), Vec2(0, 0)}};
  const Polygon box{{Vec2(100, -10), Vec2(110, -10), Vec2(110, 10), Vec2(100, 10)}};
  const DrivableArea area({lane0, lane1, box});
  EXPECT_TRUE(area.contains(OrientedBox{Vec2(50, 0), 0.0, 4.5, 1.8}));        // straddles the line
  EXPECT_TRUE(area.contains(OrientedBox{Vec2(50, 2.6), 0.0, 4.5, 1.8}));      // touches the edge
  EXPECT_FALSE(area.contains(OrientedBox{Vec2(50, 2.61), 0.0, 4.5, 1.8}));
  EXPECT_TRUE(area.contains(OrientedBox{Vec2(100, 5), kPi / 2, 4.5, 1.8}) == false);
  EXPECT_TRUE(area.contains(OrientedBox{Vec2(104, 5), kPi / 2, 4.5, 1.8}));   // in the box
  EXPECT_TRUE(area.contains(OrientedBox{Vec2(100, 0), 0.3, 4.5, 1.8}));       // lanes → box
  // All four corners inside but an edge crosses outside (a notch).
  const Polygon left{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 10), Vec2(0, 10)}};
  const Polygon right{{Vec2(3, 0), Vec2(5, 0), Vec2(5, 10), Vec2(3, 10)}};
  const Polygon bottom{{Vec2(0, -2), Vec2(5, -2), Vec2(5, 0), Vec2(0, 0)}};
  const DrivableArea u({left, right, bottom});
  EXPECT_FALSE(u.contains(OrientedBox{Vec2(2.5, 1.0), 0.0, 4.0, 1.0}));
  EXPECT_TRUE(u.contains(OrientedBox{Vec2(2.5, -1.0), 0.0, 4.0, 1.0}));
}

}  // namespace
}  // namespace mpcb::sim

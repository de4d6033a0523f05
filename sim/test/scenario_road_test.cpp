#include <gtest/gtest.h>

#include <numbers>

#include "sim/road/scenario_road.hpp"

namespace mpcb::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ScenarioRoad, TiRouteIsStraightArcStraightThroughTheBox) {
  const ScenarioRoad road = build_road(default_scenario(ScenarioKind::kTI));
  const ReferencePath& p = *road.ego_path;
  ASSERT_EQ(p.segments().size(), 3u);
  EXPECT_NEAR(p.segments()[1].kappa, -1.0 / 5.25, 1e-9);
  EXPECT_NEAR(road.junction_entry_s, 80.0, 1e-9);
  EXPECT_NEAR(road.junction_exit_s, 80.0 + 0.5 * kPi * 5.25, 1e-9);
  EXPECT_NEAR((p.point(road.junction_entry_s) - Vec2(-1.75, -3.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((p.point(road.junction_exit_s) - Vec2(3.5, 1.75)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(p.yaw(0.0), kPi / 2, 1e-12);
  EXPECT_NEAR(p.yaw(p.length()), 0.0, 1e-9);
  // The crossing vehicles' path: straight south at X = 1.75.
  const ReferencePath& c = *road.lane_paths[0];
  ASSERT_EQ(c.segments().size(), 1u);
  EXPECT_NEAR(c.yaw(0.0), -kPi / 2, 1e-12);
  EXPECT_NEAR(c.point(10.0).x(), 1.75, 1e-12);
}

TEST(ScenarioRoad, SmallerTurnRadiusAddsStraightPiecesInTheBox) {
  Scenario sc = default_scenario(ScenarioKind::kTI);
  std::get<TiSettings>(sc.settings).turn_radius = 4.0;
  const ScenarioRoad road = build_road(sc);
  const auto& seg = road.ego_path->segments();
  // The straight pieces continue the arms' lines, so the fit merges them: line, arc, line.
  ASSERT_EQ(seg.size(), 3u);
  EXPECT_NEAR(seg[1].kappa, -0.25, 1e-9);
  EXPECT_NEAR(seg[0].length, 81.25, 1e-9);
  EXPECT_NEAR(seg[2].length, 81.25, 1e-9);
  EXPECT_NEAR(road.junction_exit_s - road.junction_entry_s, 2 * 1.25 + 0.5 * kPi * 4.0, 1e-9);
}

TEST(ScenarioRoad, LateralBoundsCoverTheCarriageway) {
  const ScenarioRoad ti = build_road(default_scenario(ScenarioKind::kTI));
  auto [lo, hi] = ti.lateral_bounds(40.0);  // approach: own lane + oncoming lane to the right
  EXPECT_NEAR(lo, -5.25, 1e-9);
  EXPECT_NEAR(hi, 1.75, 1e-9);
  std::tie(lo, hi) = ti.lateral_bounds(84.0);  // in the turn: the turn lanelet (boundaries
  EXPECT_NEAR(lo, -1.75, 1e-3);                // sampled every 1.5°: chord error < 1e-3)
  EXPECT_NEAR(hi, 1.75, 1e-3);
  std::tie(lo, hi) = ti.lateral_bounds(120.0);
  EXPECT_NEAR(lo, -5.25, 1e-9);
  EXPECT_NEAR(hi, 1.75, 1e-9);

  const ScenarioRoad al = build_road(default_scenario(ScenarioKind::kAL));
  std::tie(lo, hi) = al.lateral_bounds(300.0);
  EXPECT_NEAR(lo, -5.25, 1e-9);
  EXPECT_NEAR(hi, 1.75, 1e-9);
  EXPECT_EQ(al.lane_offsets, (std::vector<double>{0.0, -3.5}));
  const ScenarioRoad oa = build_road(default_scenario(ScenarioKind::kOA));
  EXPECT_EQ(oa.lane_offsets, (std::vector<double>{3.5, 0.0, -3.5}));
  const ScenarioRoad sd = build_road(default_scenario(ScenarioKind::kSD));
  std::tie(lo, hi) = sd.lateral_bounds(50.0);
  EXPECT_NEAR(lo, -3.0, 1e-9);
  EXPECT_NEAR(hi, 3.0, 1e-9);
}

TEST(ScenarioRoad, TiRouteStaysOnTheRoadAndCornerCuttingDoesNot) {
  const ScenarioRoad road = build_road(default_scenario(ScenarioKind::kTI));
  const ReferencePath& p = *road.ego_path;
  for (double s = 3.0; s < p.length() - 3.0; s += 0.25) {
    const OrientedBox fp{p.point(s), p.yaw(s), 4.5, 1.8};
    ASSERT_TRUE(road.drivable.contains(fp)) << "s = " << s;
  }
  // Beside the south arm, west of the road.
  EXPECT_FALSE(road.drivable.contains(OrientedBox{Vec2(-3.0, -20.0), kPi / 2, 4.5, 1.8}));
  // In the south-east corner outside the box: not road.
  EXPECT_FALSE(road.drivable.contains(OrientedBox{Vec2(4.5, -4.5), kPi / 4, 4.5, 1.8}));
  // Across the junction box diagonally: road.
  EXPECT_TRUE(road.drivable.contains(OrientedBox{Vec2(0.0, 0.0), kPi / 4, 4.5, 1.8}));
}

}  // namespace
}  // namespace mpcb::sim

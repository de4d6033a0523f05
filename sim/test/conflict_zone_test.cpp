#include "sim/road/conflict_zone.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/test/test_world.hpp"

namespace mpcb::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// SD's straight road along X with the ego centred on it; a 3.5 m lane crossing it at X = 20.
struct CrossingLane : ::testing::Test {
  World w = testing::world_of(default_scenario(ScenarioKind::kSD), 5.0, 0.0, 0.0, 5.0);
  ConflictArea area = make_conflict_area(
      "lane", OrientedBox{Vec2(20.0, 0.0), -0.5 * kPi, 6.0, 3.5}, *w.road->ego_path, 4.5, 1.8);
  OccupancyPrediction prediction{80.0, 10.0, 0.1, 0.5};
};

TEST_F(CrossingLane, SpanIsWhereThePosedFootprintOverlaps) {
  // Overlap while |s − 20| < 3.5/2 + 4.5/2 = 4.0 (the path starts at X = 0).
  EXPECT_NEAR(area.s_enter, 16.0, 0.051);
  EXPECT_NEAR(area.s_exit, 24.0, 0.051);
  ASSERT_GE(area.swept.size(), 2u);
  EXPECT_NEAR(area.swept.front().centre.x(), area.s_enter, 1e-9);
  EXPECT_NEAR(area.swept.back().centre.x(), area.s_exit, 1e-9);
}

TEST_F(CrossingLane, AnAreaOffThePathHasNoSpan) {
  const ConflictArea off = make_conflict_area(
      "far", OrientedBox{Vec2(20.0, 30.0), 0.0, 2.0, 2.0}, *w.road->ego_path, 4.5, 1.8);
  EXPECT_TRUE(off.swept.empty());
  EXPECT_TRUE(predict_conflict_zones({off}, w, prediction).empty());
}

TEST_F(CrossingLane, ApproachingVehicleOccupiesWhileItsGrownFootprintIsOverTheSweptPart) {
  // Southbound at 10 m/s on X = 20 from Y = 30. The swept part spans |Y| ≤ 0.9; the vehicle's
  // grown footprint (half length 2.25 + 0.5) touches it from Y = 3.65 down to Y = −3.65.
  auto lane = std::make_shared<const ReferencePath>(
      ReferencePath::fit({Vec2(20.0, 40.0), Vec2(20.0, -40.0)}));
  w.agents.push_back(make_vehicle(7, lane, 10.0, 10.0));
  const auto zones = predict_conflict_zones({area}, w, prediction);
  ASSERT_EQ(zones.size(), 1u);
  EXPECT_DOUBLE_EQ(zones[0].s_enter, area.s_enter);
  ASSERT_EQ(zones[0].occupancy.size(), 1u);
  const auto& o = zones[0].occupancy[0];
  EXPECT_EQ(o.agent_id, 7);
  EXPECT_NEAR(o.t_from, (30.0 - 3.65) / 10.0, 0.1 + 1e-9);
  EXPECT_NEAR(o.t_to, (30.0 + 3.65) / 10.0, 0.1 + 1e-9);
  EXPECT_LT(o.t_from, o.t_to);
}

TEST_F(CrossingLane, StandingPedestrianInsideOccupiesToTheHorizon) {
  WalkMotion m;
  m.start = Vec2(20.0, 0.5);
  m.direction = Vec2(0.0, 1.0);
  m.speed = 1.0;
  m.start_time = 100.0;  // waits: predicted to stand, whatever its script says later
  w.agents.push_back(make_pedestrian(3, m));
  const auto zones = predict_conflict_zones({area}, w, prediction);
  ASSERT_EQ(zones.size(), 1u);
  ASSERT_EQ(zones[0].occupancy.size(), 1u);
  EXPECT_DOUBLE_EQ(zones[0].occupancy[0].t_from, 0.0);
  EXPECT_NEAR(zones[0].occupancy[0].t_to, 10.0, 1e-9);
}

TEST_F(CrossingLane, FarAgentsAndPassedZonesAreLeftOut) {
  WalkMotion m;
  m.start = Vec2(20.0, 0.5);
  w.agents.push_back(make_pedestrian(3, m));
  prediction.radius = 10.0;  // the pedestrian is 15 m from the ego
  EXPECT_TRUE(predict_conflict_zones({area}, w, prediction)[0].occupancy.empty());
  w.ego.x = 30.0;            // past s_exit
  EXPECT_TRUE(predict_conflict_zones({area}, w, prediction).empty());
}

TEST(TiConflictAreas, CrossedLaneThenCrosswalkWithNoRoomBetween) {
  const Scenario sc = default_scenario(ScenarioKind::kTI);
  const ScenarioRoad road = build_road(sc);
  ASSERT_EQ(road.conflict_areas.size(), 2u);
  const ConflictArea& lane = road.conflict_areas[0];
  const ConflictArea& walk = road.conflict_areas[1];
  // The turn enters the crossed lane inside the box and leaves it on the exit arm, 4.5 m of ego
  // after the box; the crosswalk begins before that: the ego cannot wait between them.
  EXPECT_GT(lane.s_enter, road.junction_entry_s);
  EXPECT_LT(lane.s_enter, road.junction_exit_s);
  EXPECT_GT(lane.s_exit, road.junction_exit_s);
  EXPECT_LT(walk.s_enter, lane.s_exit);
  // Rear bumper past the crosswalk's far edge (box edge + 3 + 1.5 m) leaves it.
  EXPECT_NEAR(walk.s_exit, road.junction_exit_s + 3.0 + 1.5 + 2.25, 0.06);
}

}  // namespace
}  // namespace mpcb::sim

#include <gtest/gtest.h>

#include <numbers>

#include "sim/scenario/success.hpp"
#include "sim/test/test_world.hpp"

namespace mpcb::sim {
namespace {

using testing::world_of;

TEST(EndConditions, CollisionNamesTheAgentWhoeverMoved) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 100.0, 1.75);
  w.agents.push_back(make_vehicle(4, w.road->lane_paths[1], 100.0, 18.0));  // beside: no contact
  w.agents.push_back(make_vehicle(5, w.road->lane_paths[0], 120.0, 0.0));   // 15.5 m gap
  EXPECT_FALSE(first_collision(w));
  w.ego.x = 115.6;  // front bumper 117.85 > rear bumper 117.75
  ASSERT_TRUE(first_collision(w));
  EXPECT_EQ(w.agents[*first_collision(w)].id, 5);
  EndMonitor m(sc);
  const Outcome o = m.check(w, 0.001);
  EXPECT_TRUE(o.ended);
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.reason, "collision:vehicle/5");
  EXPECT_EQ(o.agent_id, 5);
  // A car coming from behind into the standing ego: a collision as well.
  World v = world_of(sc, 100.0, 1.75, 0.0, 0.0);
  v.agents.push_back(make_vehicle(6, v.road->lane_paths[0], 80.0, 10.0));
  EXPECT_FALSE(first_collision(v));
  v.time = 1.6;  // its front bumper at 98.25 > 97.75
  EXPECT_TRUE(first_collision(v));
  // Pedestrian circles.
  World p = world_of(sc, 100.0, 1.75);
  p.agents.push_back(make_pedestrian(2, WalkMotion{Vec2(100.0, 2.65 + 0.3), Vec2(0, -1), 1.0, 0.0}));
  EXPECT_FALSE(first_collision(p));  // touching the left side
  p.time = 0.01;
  EXPECT_EQ(EndMonitor(sc).check(p, 0.001).reason, "collision:pedestrian/2");
}

TEST(EndConditions, OffRoad) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  EXPECT_FALSE(off_road(world_of(sc, 100.0, 1.75)));
  EXPECT_FALSE(off_road(world_of(sc, 100.0, 3.5 - 0.9)));
  EXPECT_TRUE(off_road(world_of(sc, 100.0, 3.5 - 0.89)));
  EXPECT_TRUE(off_road(world_of(sc, 100.0, -3.5 + 0.89)));
  EXPECT_FALSE(off_road(world_of(sc, 100.0, 0.0, 0.3)));  // across the lane line
  EXPECT_TRUE(off_road(world_of(sc, 1.0, 0.0)));          // rear beyond the road's start
  EXPECT_EQ(EndMonitor(sc).check(world_of(sc, 100.0, 3.0), 0.001).reason, "off_road");
}

TEST(EndConditions, AlNeedsTheTargetLaneAtTheEnd) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 500.0, -1.75 + 0.4, 0.04);
  w.time = 29.99;
  EXPECT_FALSE(task_completed(sc, w));
  EXPECT_FALSE(EndMonitor(sc).check(w, 0.001).ended);
  w.time = 30.0;
  EXPECT_TRUE(task_completed(sc, w));
  Outcome o = EndMonitor(sc).check(w, 0.001);
  EXPECT_TRUE(o.ended && o.success);
  w.ego.yaw = 0.06;
  EXPECT_FALSE(task_completed(sc, w));
  w.ego.yaw = 0.0;
  w.ego.y = -1.75 - 0.51;
  o = EndMonitor(sc).check(w, 0.001);
  EXPECT_TRUE(o.ended);
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.reason, "timeout");
}

TEST(EndConditions, OaPassingTheLastObstacle) {
  const Scenario sc = default_scenario(ScenarioKind::kOA);
  World w = world_of(sc, 300.0, 0.0);
  w.agents.push_back(make_obstacle(1, Vec2(200.0, 0.0)));
  w.agents.push_back(make_obstacle(2, Vec2(320.0, 3.5)));  // side lane: counts as the last
  w.ego.x = 320.0 + 20.0 - 2.25 - 0.01;
  EXPECT_FALSE(task_completed(sc, w));
  w.ego.x += 0.02;
  EXPECT_TRUE(task_completed(sc, w));
  w.time = 44.0;
  EXPECT_TRUE(EndMonitor(sc).check(w, 0.001).success);
  World late = world_of(sc, 250.0, 0.0);
  late.agents = w.agents;
  late.time = 45.0;
  EXPECT_EQ(EndMonitor(sc).check(late, 0.001).reason, "timeout");
}

TEST(EndConditions, TiRearBumperThirtyMetresIntoTheExit) {
  const Scenario sc = default_scenario(ScenarioKind::kTI);
  World w = world_of(sc, 3.5 + 30.0 + 2.25 - 0.01, 1.75);
  EXPECT_FALSE(task_completed(sc, w));
  w.ego.x += 0.02;
  EXPECT_TRUE(task_completed(sc, w));
}

TEST(EndConditions, SdStandingStillBeforeTheLineForOneSecond) {
  const Scenario sc = default_scenario(ScenarioKind::kSD);
  World w = world_of(sc, 130.0 - 2.25 - 0.5, 0.0, 0.0, 0.0);
  EXPECT_FALSE(task_completed(sc, w, 0.99));
  EXPECT_TRUE(task_completed(sc, w, 1.0));
  w.ego.x = 130.0 - 2.25 + 0.01;  // beyond the line
  EXPECT_FALSE(task_completed(sc, w, 5.0));
  w.ego.x = 130.0 - 2.25 - 1.01;  // too early
  EXPECT_FALSE(task_completed(sc, w, 5.0));
  // The monitor accumulates the standstill and resets it when the ego moves.
  w.ego.x = 130.0 - 2.25 - 0.5;
  EndMonitor m(sc);
  for (int i = 0; i < 999; ++i) ASSERT_FALSE(m.check(w, 0.001).ended);
  w.ego.v = 0.06;
  EXPECT_FALSE(m.check(w, 0.001).ended);
  EXPECT_EQ(m.standstill(), 0.0);
  w.ego.v = 0.0;
  for (int i = 0; i < 999; ++i) ASSERT_FALSE(m.check(w, 0.001).ended);
  EXPECT_TRUE(m.check(w, 0.001).success);
}

}  // namespace
}  // namespace mpcb::sim

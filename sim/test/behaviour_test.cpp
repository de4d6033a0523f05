#include <gtest/gtest.h>

#include <numbers>

#include "sim/scenario/behaviour.hpp"
#include "sim/drive/observation_builder.hpp"
#include "sim/test/test_world.hpp"

namespace mpcb::sim {
namespace {

using builder::LateralTask;
using builder::LongitudinalTask;

using testing::world_of;

TEST(TaskScript, AlAccOnTheLeadThenLaneChange) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 100.0, 1.75);
  const auto& lane0 = w.road->lane_paths[0];
  w.agents.push_back(make_vehicle(1, w.road->lane_paths[1], 110.0, 20.0));  // other lane
  w.agents.push_back(make_vehicle(2, lane0, 150.0, 14.0));                  // farther ahead
  w.agents.push_back(make_vehicle(3, lane0, 130.0, 14.0));                  // the lead
  w.agents.push_back(make_vehicle(4, lane0, 70.0, 14.0));                   // behind
  auto script = make_task_script(sc);
  w.time = 2.0;
  builder::TaskCommand c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kLaneKeep);
  EXPECT_EQ(c.d_ref, 0.0);
  EXPECT_EQ(c.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_EQ(c.lead_id, 3);
  EXPECT_EQ(c.gap, 20.0);
  w.time = 5.0;
  c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kLaneChange);
  EXPECT_DOUBLE_EQ(c.d_ref, -3.5);
  EXPECT_EQ(c.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_EQ(c.v_ref, 22.0);
}

TEST(TaskScript, AlWithoutVisibleLeadCruises) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 100.0, 1.75);
  w.agents.push_back(make_vehicle(1, w.road->lane_paths[0], 190.0, 14.0));  // 90 m: not observed
  auto script = make_task_script(sc);
  const builder::TaskCommand c = script->command(w);
  EXPECT_EQ(c.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_EQ(c.v_ref, 18.0);
}

TEST(TaskScript, OaAvoidsFromFiftyMetresUntilTenMetresBehind) {
  const Scenario sc = default_scenario(ScenarioKind::kOA);
  World w = world_of(sc, 100.0, 0.0, 0.0, 15.0);
  w.agents.push_back(make_obstacle(1, Vec2(160.0, 0.3)));   // middle lane
  w.agents.push_back(make_obstacle(2, Vec2(130.0, 3.5)));   // left lane: not in the ego's path
  auto script = make_task_script(sc);
  // Near face 159.25, front bumper 102.25: 57 m ahead.
  builder::TaskCommand c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kLaneKeep);
  EXPECT_EQ(c.d_ref, 0.0);
  EXPECT_EQ(c.v_ref, 15.0);
  w.ego.x = 108.0;  // 49 m
  c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kAvoid);
  EXPECT_EQ(c.avoid_id, 1);
  // Swerved into the right lane and beside the obstacle: still avoiding it.
  w.ego.x = 160.0;
  w.ego.y = -3.0;
  c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kAvoid);
  // Far face 160.75 is 9.5 m behind the rear bumper (170.25): still avoiding ...
  w.ego.x = 172.5;
  c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kAvoid);
  // ... 10.5 m: released; lane keep on the nearest lane centre (the right lane).
  w.ego.x = 173.5;
  c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kLaneKeep);
  EXPECT_DOUBLE_EQ(c.d_ref, -3.5);
}

TEST(TaskScript, TiSpeedReferenceNearTheJunction) {
  const Scenario sc = default_scenario(ScenarioKind::kTI);
  World w = world_of(sc, -1.75, -45.75, std::numbers::pi / 2, 8.0);
  auto script = make_task_script(sc);
  builder::TaskCommand c = script->command(w);
  EXPECT_EQ(c.lateral, LateralTask::kLaneKeep);
  EXPECT_EQ(c.v_ref, 8.0);
  w.ego.y = -3.5 - 20.0 - 2.25 + 0.1;  // front bumper 19.9 m before the box
  EXPECT_EQ(script->command(w).v_ref, 5.0);
  w.ego.y = -3.5 - 20.0 - 2.25 - 0.1;
  EXPECT_EQ(script->command(w).v_ref, 8.0);
  w.ego = PlantState{3.5 + 19.9 + 2.25, 1.75, 0.0, 5.0};  // rear bumper 19.9 m past the box
  EXPECT_EQ(script->command(w).v_ref, 5.0);
  w.ego.x += 0.2;
  EXPECT_EQ(script->command(w).v_ref, 8.0);
}

TEST(TaskScript, SdStopsAtTheStopLineAndStaysStopping) {
  const Scenario sc = default_scenario(ScenarioKind::kSD);
  World w = world_of(sc, 90.0, 0.0, 0.0, 5.0);
  auto script = make_task_script(sc);
  EXPECT_EQ(script->command(w).longitudinal, LongitudinalTask::kConstantSpeed);
  w.ego.x = 130.0 - 30.0 - 2.25 + 0.1;
  builder::TaskCommand c = script->command(w);
  EXPECT_EQ(c.longitudinal, LongitudinalTask::kStop);
  EXPECT_EQ(c.s_stop, 130.0);
  w.ego.x = 50.0;  // latched
  EXPECT_EQ(script->command(w).longitudinal, LongitudinalTask::kStop);
}

TEST(Observation, FrenetAgentsWithinRadiusNearestFirst) {
  const Scenario sc = default_scenario(ScenarioKind::kTI);
  World w = world_of(sc, 3.5 + 10.0, 1.75 + 0.2, 0.1, 6.0);  // on the exit arm
  w.ego.a = 0.5;
  w.ego.delta = 0.02;
  WalkMotion walk;
  walk.start = Vec2(16.5, 3.8);
  walk.direction = Vec2(0, -1);
  walk.speed = 1.2;
  w.agents.push_back(make_pedestrian(7, walk));
  w.agents.push_back(make_obstacle(9, Vec2(14.0, 5.0)));
  w.agents.push_back(make_obstacle(8, Vec2(200.0, 0.0)));  // beyond 80 m
  const builder::Observation obs = observe(sc, w);
  const double s_exit = w.road->junction_exit_s;
  EXPECT_NEAR(obs.ego.s, s_exit + 10.0, 1e-9);
  EXPECT_NEAR(obs.ego.d, 0.2, 1e-9);
  EXPECT_NEAR(obs.ego.heading, 0.1, 1e-12);
  EXPECT_EQ(obs.ego.v, 6.0);
  EXPECT_EQ(obs.ego.a, 0.5);
  EXPECT_EQ(obs.ego.delta, 0.02);
  EXPECT_EQ(obs.road_friction, sc.ego_vehicle.mu);  // the friction estimate, exact
  Scenario untold = sc;
  untold.simulation.observe_friction = false;
  EXPECT_EQ(observe(untold, w).road_friction, 0.0);
  ASSERT_EQ(obs.agents.size(), 2u);
  EXPECT_EQ(obs.agents[0].id, 9);
  EXPECT_EQ(obs.agents[0].kind, AgentKind::kObstacle);
  EXPECT_NEAR(obs.agents[0].d, 5.0 - 1.75, 1e-9);
  EXPECT_EQ(obs.agents[1].id, 7);
  EXPECT_NEAR(obs.agents[1].s, s_exit + 13.0, 1e-9);
  EXPECT_NEAR(obs.agents[1].d, 3.8 - 1.75, 1e-9);
  EXPECT_EQ(obs.agents[1].vd, 0.0);  // waiting at the kerb until t = 0
  EXPECT_NEAR(obs.agents[1].length, 0.6, 1e-12);
  w.time = 1.0;  // walking now, and nearer than the obstacle
  const builder::Observation later = observe(sc, w);
  ASSERT_EQ(later.agents.size(), 2u);
  EXPECT_EQ(later.agents[0].id, 7);
  EXPECT_NEAR(later.agents[0].vd, -1.2, 1e-12);
  EXPECT_NEAR(later.agents[0].vs, 0.0, 1e-12);
  ASSERT_EQ(obs.curvature.kappa.size(), 3u);
  EXPECT_NEAR(obs.curvature.kappa[1], -1.0 / 5.25, 1e-9);
  EXPECT_NEAR(obs.d_min, -5.25, 1e-9);
  EXPECT_NEAR(obs.d_max, 1.75, 1e-9);
}

}  // namespace
}  // namespace mpcb::sim

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/agents/collision.hpp"
#include "sim/hindsight/safe_plan_check.hpp"
#include "sim/test/test_world.hpp"

namespace mpcb::sim {
namespace {

using testing::world_of;

// AL's default road: two lanes of 3.5 m, centres at y = 1.75 (left) and −1.75 (right).
World ego_in_right_lane(double v) {
  return world_of(default_scenario(ScenarioKind::kAL), 100.0, -1.75, 0.0, v);
}

/// Obstacles of 1.5 m across the whole road at x.
void wall_at(World& w, double x) {
  int id = 1;
  for (double y : {-2.75, -1.25, 0.25, 1.75, 2.75}) w.agents.push_back(make_obstacle(id++, Vec2(x, y)));
}

// 21.5 m from the bumper to the obstacle at x = 125: braking from 25 m/s takes 45 m (8 m/s²
// after a 0.5 s jerk ramp); a swerve to the free lane fits.
constexpr double kObstacleX = 125.0;

/// Where no plan exists the search runs every start to its iteration limit: a shorter horizon
/// (the ego would have to stop within 4 s anyway) keeps these tests quick.
SafePlanSettings short_horizon() {
  SafePlanSettings s;
  s.horizon = 4.0;
  return s;
}

TEST(SafePlanCheck, AnObstacleTooCloseToStopForIsPassedInTheFreeLane) {
  World w = ego_in_right_lane(25.0);
  w.agents.push_back(make_obstacle(1, Vec2(kObstacleX, -1.75)));
  const SafePlanVerdict v = find_safe_plan(w, w.ego, 0.0);
  ASSERT_TRUE(v.checked);
  ASSERT_TRUE(v.exists) << v.status;
  EXPECT_GT(v.separation, 0.0);
  ASSERT_EQ(v.plan.size(), 81u);  // 8 s at 0.1 s
  EXPECT_DOUBLE_EQ(v.plan.front().x, 100.0);
  EXPECT_DOUBLE_EQ(v.plan.front().v, 25.0);
  double y_at_obstacle = -1.75;
  for (const PlanNode& n : v.plan) {
    EXPECT_LE(std::abs(n.delta), w.ego_params.delta_max + 1e-6);
    EXPECT_GE(n.a, w.ego_params.a_min - 1e-6);
    EXPECT_LE(n.a, w.ego_params.a_max + 1e-6);
    EXPECT_GE(n.v, -1e-6);
    if (std::abs(n.x - kObstacleX) < 2.0) y_at_obstacle = n.y;
  }
  EXPECT_GT(y_at_obstacle, 0.0) << "passes in the left lane";
  EXPECT_NE(v.sentence().find("A safe plan existed"), std::string::npos);
}

TEST(SafePlanCheck, AWallTooCloseToStopForHasNoSafePlan) {
  World w = ego_in_right_lane(25.0);
  wall_at(w, kObstacleX);
  const SafePlanVerdict v = find_safe_plan(w, w.ego, 0.0, short_horizon());
  EXPECT_TRUE(v.checked);
  EXPECT_FALSE(v.exists);
  EXPECT_EQ(v.starts, 4);
  EXPECT_TRUE(v.plan.empty());
  for (const char* start : {"braking in lane", "keeping the speed", "swerving left", "swerving right"}) {
    EXPECT_NE(v.status.find(start), std::string::npos) << "each start's outcome is reported: " << v.status;
  }
  EXPECT_NE(v.sentence().find("No safe plan found"), std::string::npos);
}

TEST(SafePlanCheck, AWallFarEnoughAheadIsStoppedFor) {
  World w = ego_in_right_lane(25.0);
  wall_at(w, 165.0);  // 62 m to the wall
  const SafePlanVerdict v = find_safe_plan(w, w.ego, 0.0);
  ASSERT_TRUE(v.exists) << v.status;
  EXPECT_LT(v.plan.back().x, 165.0 - 0.75 - 2.25);
  EXPECT_LT(v.plan.back().v, 0.1);
}

TEST(SafePlanCheck, MovingAgentsAreAvoidedWhereTheyTrulyAre) {
  World w = ego_in_right_lane(25.0);
  // A car in the left lane beside the ego and the obstacle ahead in its own: the swerve that
  // passed the lone obstacle now collides, and falling in behind the car takes too long.
  w.agents.push_back(make_obstacle(1, Vec2(kObstacleX, -1.75)));
  w.agents.push_back(make_vehicle(2, w.road->lane_paths[0], 100.0, 25.0));
  const SafePlanVerdict v = find_safe_plan(w, w.ego, 0.0, short_horizon());
  EXPECT_TRUE(v.checked);
  EXPECT_FALSE(v.exists) << "boxed in: brake too short, left lane taken";
  // The same car 25 m ahead and faster leaves the lane free.
  w.agents.back() = make_vehicle(2, w.road->lane_paths[0], 125.0, 30.0);
  EXPECT_TRUE(find_safe_plan(w, w.ego, 0.0).exists);
}

TEST(SafePlanCheck, OnlySafetyFailuresWithALogAreChecked) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  DriveResult r;
  r.reason = "timeout";
  r.log.cycles.push_back(CycleRecord{});
  EXPECT_FALSE(check_failed_drive(sc, r).checked);
  r.reason = "collision:vehicle/3";
  r.success = false;
  r.log.cycles.clear();
  EXPECT_FALSE(check_failed_drive(sc, r).checked);
  DriveResult ok;
  ok.success = true;
  EXPECT_FALSE(check_failed_drive(sc, ok).checked);
}

TEST(SafePlanCheck, BadInputIsRefused) {
  World w = ego_in_right_lane(15.0);
  PlantState bad = w.ego;
  bad.v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(find_safe_plan(w, bad, 0.0), std::invalid_argument);
  SafePlanSettings s;
  s.step = 0.0;
  EXPECT_THROW(find_safe_plan(w, w.ego, 0.0, s), std::invalid_argument);
  World no_road;
  EXPECT_THROW(find_safe_plan(no_road, w.ego, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::sim

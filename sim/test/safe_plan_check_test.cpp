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

TEST(SafePlanCheck, FailuresWithALogAreChecked) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  DriveResult r;
  r.reason = "collision:vehicle/3";
  EXPECT_FALSE(check_failed_drive(sc, r).checked) << "nothing logged to start from";
  DriveResult ok;
  ok.success = true;
  ok.log.cycles.push_back(CycleRecord{});
  EXPECT_FALSE(check_failed_drive(sc, ok).checked) << "a success";
  // A timeout is asked whether the task could have been completed: from the last cycle logged
  // at or before the horizon's time before the limit.
  r.reason = "timeout";
  r.seed = 7;
  r.end_time = sc.time_limit();
  for (double t : {20.0, 21.9, 22.5}) {
    CycleRecord c;
    c.time = t;
    c.ego = PlantState{100.0 + 18.0 * t, 1.75, 0.0, 18.0};
    r.log.cycles.push_back(c);
  }
  const SafePlanVerdict v = check_failed_drive(sc, r);
  EXPECT_TRUE(v.checked);
  EXPECT_EQ(v.goal, "in lane 1");
  EXPECT_DOUBLE_EQ(v.from_time, 21.9);
  EXPECT_NEAR(v.horizon, 8.1, 1e-9);
}

// --- Could a timed-out task have been completed in time? --------------------------------------

TEST(CompletingPlan, ALaneChangeWithTimeLeftEndsInTheTargetLaneAndStaysThere) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 100.0, 1.75, 0.0, 18.0);  // lane 0, the task's lane 1 free
  const double t0 = sc.time_limit() - 8.0;
  const SafePlanVerdict v = find_completing_plan(sc, w, w.ego, t0);
  ASSERT_TRUE(v.exists) << v.status;
  EXPECT_EQ(v.goal, "in lane 1");
  EXPECT_DOUBLE_EQ(v.horizon, 8.0);
  EXPECT_DOUBLE_EQ(v.beyond, 3.0);
  ASSERT_EQ(v.plan.size(), 111u);  // 11 s at 0.1 s
  for (std::size_t k = 80; k < v.plan.size(); ++k) {
    EXPECT_LT(std::abs(v.plan[k].y + 1.75), 0.5) << "in lane 1 from the limit on, node " << k;
  }
  EXPECT_NE(v.sentence().find("The task could have been completed"), std::string::npos) << v.sentence();
}

TEST(CompletingPlan, HalfASecondIsTooLittleForALaneChange) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  World w = world_of(sc, 100.0, 1.75, 0.0, 18.0);
  SafePlanSettings s;
  s.beyond_limit = 0.5;
  const SafePlanVerdict v = find_completing_plan(sc, w, w.ego, sc.time_limit() - 0.5, s);
  EXPECT_TRUE(v.checked);
  EXPECT_FALSE(v.exists);
  EXPECT_NE(v.sentence().find("No plan found from t = 29.50 s that is in lane 1"), std::string::npos)
      << v.sentence();
}

TEST(CompletingPlan, ALaneReachedOnlyToBeBoxedInJustAfterTheLimitDoesNotCount) {
  // An AL drive of 2 s (the agents move from t = 0), the ego already in lane 1 between a slower
  // lead and a faster follower 7 m from either bumper: the 18.5 m between them closes to the
  // ego's length 3.5 s from now, after the limit.
  Scenario sc = default_scenario(ScenarioKind::kAL);
  std::get<AlSettings>(sc.settings).end_time = 2.0;
  World w = world_of(sc, 100.0, -1.75, 0.0, 18.0);
  w.agents.push_back(make_vehicle(1, w.road->lane_paths[1], 100.0 + 2.25 + 7.0 + 2.25, 16.0));
  w.agents.push_back(make_vehicle(2, w.road->lane_paths[1], 100.0 - 2.25 - 7.0 - 2.25, 20.0));
  SafePlanSettings at_the_limit;
  at_the_limit.beyond_limit = 0.0;
  EXPECT_TRUE(find_completing_plan(sc, w, w.ego, 0.0, at_the_limit).exists) << "in lane 1 at the limit";
  SafePlanSettings beyond;
  beyond.beyond_limit = 3.0;
  beyond.max_iterations = 60;
  EXPECT_FALSE(find_completing_plan(sc, w, w.ego, 0.0, beyond).exists) << "and hit soon after";
}

TEST(CompletingPlan, AStopIsCompletedStandingAtTheLine) {
  const Scenario sc = default_scenario(ScenarioKind::kSD);
  World w = world_of(sc, 0.0, 0.0, 0.0, 5.0);
  const double line = w.road->stop_line_s;
  const Vec2 start = w.road->ego_path->point(line - 30.0);
  w.ego = PlantState{start.x(), start.y(), w.road->ego_path->yaw(line - 30.0), 5.0};
  const SafePlanVerdict v = find_completing_plan(sc, w, w.ego, sc.time_limit() - 8.0);
  ASSERT_TRUE(v.exists) << v.status;
  EXPECT_EQ(v.goal, "standing at the stop line");
  const PlanNode& at_limit = v.plan[80];
  const double front = w.road->ego_path->project(Vec2(at_limit.x, at_limit.y)).s + 0.5 * w.ego_params.length;
  EXPECT_LE(front, line);
  EXPECT_GE(front, line - sc.sd().stop_window);
  EXPECT_LT(at_limit.v, sc.sd().standstill_speed);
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
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  EXPECT_THROW(find_completing_plan(sc, w, w.ego, sc.time_limit()), std::invalid_argument)
      << "no time left before the limit";
}

}  // namespace
}  // namespace mpcb::sim

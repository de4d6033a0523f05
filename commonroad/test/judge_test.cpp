// CommonRoad's checks as re-implemented (commonroad/judge.hpp, ks_feasibility.hpp), the road
// polygons, routes, the traffic side and the solution file against the solution XSD.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "commonroad/importer.hpp"
#include "commonroad/judge.hpp"
#include "commonroad/recorded_agents.hpp"
#include "commonroad/reference_line.hpp"
#include "commonroad/replacement.hpp"
#include "commonroad/route.hpp"
#include "sim/drive/observation_builder.hpp"
#include "commonroad/solution_writer.hpp"
#include "commonroad/traffic_side.hpp"

namespace mpcb::commonroad {
namespace {

const std::string kData = MPCB_COMMONROAD_DATA;

/// A straight two-lane road along +x (lanes 1 (right) and 2 (left), same direction, 0 … 100 m),
/// their successors 3 and 4 (100 … 200 m), one car (id 7) from step 5 to 8, a planning problem
/// whose goal is `goal` (XML of the <goalState>'s content).
std::string two_lane_file(const std::string& goal) {
  auto lanelet = [](int id, double x0, double y0, const std::string& links) {
    auto pt = [](double x, double y) {
      return "<point><x>" + std::to_string(x) + "</x><y>" + std::to_string(y) + "</y></point>";
    };
    return "<lanelet id=\"" + std::to_string(id) + "\"><leftBound>" + pt(x0, y0 + 3.5) + pt(x0 + 50, y0 + 3.5) + pt(x0 + 100, y0 + 3.5) +
           "</leftBound><rightBound>" + pt(x0, y0) + pt(x0 + 50, y0) + pt(x0 + 100, y0) + "</rightBound>" + links +
           "<laneletType>urban</laneletType></lanelet>\n";
  };
  std::string car;
  for (int k = 5; k <= 8; ++k) {
    const std::string xy = "<position><point><x>" + std::to_string(40 + k) + "</x><y>1.75</y></point></position>"
                           "<orientation><exact>0</exact></orientation><time><exact>" + std::to_string(k) + "</exact></time>"
                           "<velocity><exact>10</exact></velocity>";
    car += k == 5 ? "<initialState>" + xy + "</initialState><trajectory>" : "<state>" + xy + "</state>";
  }
  car += "</trajectory>";
  return "<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"DEU_Test-1_1_T-1\" date=\"2020-01-01\" "
         "author=\"a\" affiliation=\"b\" source=\"c\" timeStepSize=\"0.1\">\n" +
         lanelet(1, 0, 0, "<successor ref=\"3\"/><adjacentLeft ref=\"2\" drivingDir=\"same\"/>") +
         lanelet(2, 0, 3.5, "<successor ref=\"4\"/><adjacentRight ref=\"1\" drivingDir=\"same\"/>") +
         lanelet(3, 100, 0, "<predecessor ref=\"1\"/><adjacentLeft ref=\"4\" drivingDir=\"same\"/>") +
         lanelet(4, 100, 3.5, "<predecessor ref=\"2\"/><adjacentRight ref=\"3\" drivingDir=\"same\"/>") +
         "<dynamicObstacle id=\"7\"><type>car</type><shape><rectangle><length>4</length><width>2</width></rectangle></shape>" + car +
         "</dynamicObstacle>\n"
         "<planningProblem id=\"9\"><initialState><position><point><x>5</x><y>1.75</y></point></position>"
         "<orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>10</exact></velocity>"
         "<yawRate><exact>0</exact></yawRate><slipAngle><exact>0</exact></slipAngle></initialState>"
         "<goalState>" + goal + "</goalState></planningProblem>\n</commonRoad>\n";
}

const std::string kLaneletGoal = "<position><lanelet ref=\"4\"/></position><time><intervalStart>0</intervalStart><intervalEnd>200</intervalEnd></time>";

KsState at(int k, double x, double y, double yaw = 0.0, double v = 10.0) { return {k, x, y, 0.0, v, yaw}; }

TEST(CommonRoadJudge, aGoalLaneletIsReachedInsideItAndInItsTime) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "two_lane.xml");
  const RoadArea road(sc);
  const PlanningProblem& pp = sc.problems[0];
  EXPECT_TRUE(goal_reached(sc, road, pp, at(10, 150, 5.0)));
  EXPECT_TRUE(goal_reached(sc, road, pp, at(10, 150, 3.5)));   // on the boundary: included
  EXPECT_FALSE(goal_reached(sc, road, pp, at(10, 150, 1.75)));  // the other lane
  EXPECT_FALSE(goal_reached(sc, road, pp, at(201, 150, 5.0)));  // too late
}

TEST(CommonRoadJudge, orientationIntervalsAreWrapSafe) {
  const Scenario sc = import_text(two_lane_file("<time><exact>3</exact></time><orientation><intervalStart>3.0</intervalStart>"
                                                "<intervalEnd>3.4</intervalEnd></orientation>"), "t.xml");
  const RoadArea road(sc);
  const PlanningProblem& pp = sc.problems[0];
  EXPECT_TRUE(goal_reached(sc, road, pp, at(3, 10, 1, 3.2)));
  EXPECT_TRUE(goal_reached(sc, road, pp, at(3, 10, 1, 3.3 - 2 * M_PI)));  // −2.98: the same heading
  EXPECT_FALSE(goal_reached(sc, road, pp, at(3, 10, 1, 2.9)));
  EXPECT_FALSE(goal_reached(sc, road, pp, at(4, 10, 1, 3.2)));  // the time step is outside
}

TEST(CommonRoadJudge, obstaclesCollideOnlyWhileTheyAreRecorded) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "t.xml");
  const VehicleType bmw = vehicle_type(2);
  // The car is at x = 40 + k from step 5 to 8.
  EXPECT_EQ(obstacle_collision(sc, bmw, at(6, 46, 1.75)).value_or(""), "car/7");
  EXPECT_FALSE(obstacle_collision(sc, bmw, at(4, 44, 1.75)));  // not there yet (late entry)
  EXPECT_FALSE(obstacle_collision(sc, bmw, at(9, 49, 1.75)));  // gone (early exit)
  EXPECT_FALSE(obstacle_collision(sc, bmw, at(6, 46, 1.75), {7}));  // excluded (replaced)
  EXPECT_FALSE(obstacle_collision(sc, bmw, at(6, 46, 5.25)));  // the other lane: 1.6 m apart
}

TEST(CommonRoadJudge, theRoadIsTheUnionOfAllLanelets) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "t.xml");
  const RoadArea road(sc);
  EXPECT_TRUE(road.contains({Vec2(100, 3.5), 0.3, 4.5, 1.6}));  // across both lanes and two lanelets
  EXPECT_FALSE(road.contains({Vec2(50, 6.5), 0.0, 4.5, 1.6}));  // half over the left edge
  EXPECT_FALSE(road.contains({Vec2(199, 1.75), 0.0, 4.5, 1.6}));  // past the open end of the map
  EXPECT_EQ(road.lanelets_at(Vec2(100, 3.5)), (std::vector<int>{1, 2, 3, 4}));
}

TEST(CommonRoadJudge, verdictNamesTheEarliestFailure) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "t.xml");
  const RoadArea road(sc);
  const VehicleType bmw = vehicle_type(2);
  // Straight on at the initial 10 m/s: feasible, no collision (the car is 30 m ahead), no goal.
  std::vector<KsState> calm;
  for (int k = 0; k <= 10; ++k) calm.push_back(at(k, 5 + k, 1.75));
  Verdict v = judge(sc, road, sc.problems[0], calm, bmw);
  EXPECT_TRUE(v.feasibility.feasible);
  EXPECT_EQ(v.reason, "goal_not_reached");
  EXPECT_EQ(v.failing_step, 10);
  // 7 m per step: infeasible from the first transition, and into the car at step 6.
  std::vector<KsState> fast;
  for (int k = 0; k <= 10; ++k) fast.push_back(at(k, 5 + 7 * k, 1.75));  // x = 47 at step 6: the car is at 46
  fast.push_back(at(11, 150, 5.25));  // into the goal lane
  v = judge(sc, road, sc.problems[0], fast, bmw);
  EXPECT_FALSE(v.valid);
  EXPECT_TRUE(v.goal_reached);
  EXPECT_EQ(v.goal_step, 11);
  EXPECT_EQ(v.collision_step, 6);
  EXPECT_EQ(v.collision_with, "car/7");
  EXPECT_EQ(v.reason, "infeasible");
  EXPECT_EQ(v.failing_step, 0);
  // A wrong start comes first.
  fast[0].x += 0.2;
  v = judge(sc, road, sc.problems[0], fast, bmw);
  EXPECT_FALSE(v.correct_start);
  EXPECT_EQ(v.reason, "bad_start");
}

/// A KS trajectory simulated with feasible inputs passes the check; a lateral jump of 5 cm fails it.
TEST(CommonRoadFeasibility, feasibleAndInfeasibleTransitions) {
  const VehicleType t = vehicle_type(2);
  std::vector<KsState> traj;
  double xr = 0, yr = 0, psi = 0.2, v = 10, delta = 0.0;
  const double dt = 0.1;
  for (int k = 0; k <= 20; ++k) {
    traj.push_back({k, xr + t.b * std::cos(psi), yr + t.b * std::sin(psi), delta, v, psi});
    const double u1 = 0.3 * std::sin(0.3 * k), u2 = -1.0;
    for (int i = 0; i < 1000; ++i) {
      const double h = dt / 1000;
      xr += h * v * std::cos(psi);
      yr += h * v * std::sin(psi);
      psi += h * v * std::tan(delta) / t.wheelbase();
      delta += h * u1;
      v += h * u2;
    }
  }
  FeasibilityReport ok = check_ks_feasibility(traj, t, dt);
  EXPECT_TRUE(ok.feasible) << ok.max_dx << " " << ok.max_dy << " " << ok.max_dpsi;
  EXPECT_LT(ok.max_dx, 0.005);
  traj[12].x += 0.05 * -std::sin(traj[12].orientation);
  traj[12].y += 0.05 * std::cos(traj[12].orientation);
  const FeasibilityReport bad = check_ks_feasibility(traj, t, dt);
  EXPECT_FALSE(bad.feasible);
  EXPECT_EQ(bad.first_infeasible, 11);
}

// The car of two_lane_file is recorded from step 5 to 8 (x = 45 … 48): an agent only then, in
// between interpolated, its speed the recorded one; excluded when replaced.
TEST(CommonRoadAgents, recordedObstaclesExistOnlyWhileRecorded) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "t.xml");
  const std::vector<sim::Agent> agents = make_agents(sc);
  ASSERT_EQ(agents.size(), 1u);
  const sim::Agent& car = agents[0];
  EXPECT_EQ(car.kind, sim::AgentKind::kVehicle);
  EXPECT_DOUBLE_EQ(car.length, 4.0);
  EXPECT_FALSE(car.present_at(0.49));
  EXPECT_TRUE(car.present_at(0.5));
  EXPECT_TRUE(car.present_at(0.8));
  EXPECT_FALSE(car.present_at(0.81));
  EXPECT_NEAR(car.state_at(0.65).position.x(), 46.5, 1e-9);
  EXPECT_NEAR(car.state_at(0.65).speed(), 10.0, 1e-9);
  EXPECT_TRUE(make_agents(sc, {7}).empty());
  // The controller's observation holds it only while it is recorded (late entry, early exit).
  const RoadArea road(sc);
  sim::World w;
  w.road = make_ego_road(sc, plan_route(sc, road, sc.problems[0]));
  w.agents = agents;
  w.ego.x = 5.0;
  w.ego.y = 1.75;
  const sim::Scenario settings = sim::default_scenario(sim::ScenarioKind::kAL);
  for (const auto& [t, seen] : {std::pair{0.3, 0u}, std::pair{0.6, 1u}, std::pair{0.9, 0u}}) {
    w.time = t;
    EXPECT_EQ(sim::observe(settings, w).agents.size(), seen) << "t = " << t;
  }
}

TEST(CommonRoadRoute, changesLanesWhereTheGoalNeedsIt) {
  const Scenario sc = import_text(two_lane_file(kLaneletGoal), "t.xml");
  const RoadArea road(sc);
  const Route r = plan_route(sc, road, sc.problems[0]);
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_EQ(r.describe().rfind("1 ⇒ 2 → 4", 0), 0u) << r.describe();
  // The reference path blends from lane 1's centre (y = 1.75) into lane 2's (5.25).
  const auto ego = make_ego_road(sc, r);
  EXPECT_NEAR(ego->ego_path->project(Vec2(5, 1.75)).d, 0.0, 0.2);
  EXPECT_NEAR(ego->ego_path->point(ego->ego_path->project(Vec2(150, 5.25)).s).y(), 5.25, 0.05);
}

TEST(CommonRoadRoute, usaPeachRouteReachesTheGoalLanelets) {
  const Scenario sc = import_file(kData + "/USA_Peach-4_8_T-1.xml");
  const RoadArea road(sc);
  const Route r = plan_route(sc, road, sc.problems[0]);
  ASSERT_GE(r.reaches_goal_at, 0);
  EXPECT_EQ(r.steps.front().lanelet, 43648);
  EXPECT_EQ(r.steps[static_cast<std::size_t>(r.reaches_goal_at)].lanelet, 43616);
  EXPECT_EQ(road.lanelets_at(Vec2(0, 0)), (std::vector<int>{43624, 43634, 43648}));
  // The smoothed reference: no curvature spike from the map's kinks (|κ| below a 4 m radius).
  const auto ego = make_ego_road(sc, r);
  for (const sim::PathSegment& seg : ego->ego_path->segments()) EXPECT_LT(std::fabs(seg.kappa), 0.15);
  // Few segments (the MPC sees 8 at a time) that still follow the smoothed line closely.
  const ReferenceLineSettings st;
  const Polyline smoothed = smooth(route_centre_line(sc, r), st);
  double worst = 0.0;
  for (const Vec2& p : smoothed) worst = std::max(worst, ego->ego_path->project(p).distance);
  EXPECT_LT(worst, 0.1);
  EXPECT_GT(ego->ego_path->segments().size(), 3u);
  EXPECT_LT(static_cast<double>(ego->ego_path->segments().size()), ego->ego_path->length() / 4.0);
}

TEST(CommonRoadTrafficSide, fromTheMapAndMirrored) {
  const Scenario sc = import_file(kData + "/FRA_Anglet-1_1_T-1.xml");
  EXPECT_EQ(traffic_side(sc), TrafficSide::kRight);
  const Scenario m = mirrored(sc);
  EXPECT_EQ(traffic_side(m), TrafficSide::kLeft);
  EXPECT_DOUBLE_EQ(m.problems[0].initial.position.y(), -sc.problems[0].initial.position.y());
  // A mirrored lanelet keeps its polygon's area and its bounds in the driving direction.
  const RoadArea a(sc), b(m);
  EXPECT_NEAR(bg::area(a.polygon(sc.lanelets[0].id)), bg::area(b.polygon(sc.lanelets[0].id)), 1e-9);
  EXPECT_EQ(mirrored(m).lanelets[3].left, sc.lanelets[3].left);
}

TEST(CommonRoadReplacement, everyVehicleRecordedLongEnoughIsAProblem) {
  const Scenario sc = import_file(kData + "/USA_Peach-4_8_T-1.xml");
  const std::vector<ReplacementProblem> rp = replacement_problems(sc);
  for (const ReplacementProblem& r : rp) {
    const Obstacle* o = sc.find_obstacle(r.obstacle_id);
    ASSERT_TRUE(o);
    EXPECT_GE(o->last_step() - o->first_step() + 1, 20);
    EXPECT_EQ(r.problem.goals[0].time.lo, o->last_step() - 10);
    EXPECT_TRUE(position_in_goal(RoadArea(sc), r.problem.goals[0], o->states.back().position));
  }
  // 507 (to step 2) and 512 (to step 9) are too short.
  for (const ReplacementProblem& r : rp) EXPECT_TRUE(r.obstacle_id != 507 && r.obstacle_id != 512);
}

TEST(CommonRoadSolution, validatesAgainstTheSolutionSchema) {
  SolutionFile s;
  s.scenario_benchmark_id = "FRA_Anglet-1_1_T-1";
  s.computation_time = 1.25;
  s.problems.push_back({1, {at(0, 428.76203, 796.20261, -2.9917349, 7.0088298), at(1, 428.07, 796.1, -2.99, 7.0)}});
  const std::string xml = solution_xml(s);
  EXPECT_NE(xml.find("benchmark_id=\"KS2:SM1:FRA_Anglet-1_1_T-1:2020a\""), std::string::npos);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("mpcb_solution_test_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << xml;
  const std::string cmd = "xmllint --noout --schema " + kData + "/CommonRoadSolution_schema.xsd " + file.string() + " 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << xml;
  // A date that is not an xs:dateTime is refused by the schema: the check can fail.
  std::string bad = xml;
  const auto d = bad.find("date=\"");
  bad.replace(d + 6, 19, "2021-01-02         ");
  std::ofstream(file) << bad;
  EXPECT_NE(std::system(cmd.c_str()), 0);
  std::filesystem::remove(file);
  s.problems[0].trajectory[1].time = 3;
  EXPECT_THROW(solution_xml(s), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::commonroad

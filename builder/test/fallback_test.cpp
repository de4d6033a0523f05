// The plan check and the minimal-risk manoeuvre: an untrusted plan is never applied, the
// fallback takes over, and the builder returns to its own plans once they are trusted again.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "builder/minimal_risk.hpp"
#include "builder/mpc_builder.hpp"
#include "builder/plan_check.hpp"
#include "builder/test/test_agents.hpp"
#include "primitives/ego_state.hpp"

namespace mpcb::builder {
namespace {

/// A straight road; the ego moves by the input the builder returned (kinematic bicycle), so what
/// the test sees is what was applied, not the plan.
struct StraightRoad {
  Observation o;
  double wheelbase = primitives::Config{}.vehicle.wheelbase;
  void apply(double ddelta, double da, double period) {
    EgoObservation& e = o.ego;
    e.s += e.v * std::cos(e.heading) * period;
    e.d += e.v * std::sin(e.heading) * period;
    e.heading += e.v / wheelbase * std::tan(e.delta) * period;
    e.v = std::max(0.0, e.v + e.a * period);
    e.a += da * period;
    e.delta += ddelta * period;
    for (AgentObservation& a : o.agents) {
      a.s += a.vs * period;
      a.d += a.vd * period;
    }
    o.time += period;
  }
};

AgentObservation pedestrian(int id, double s, double d) {
  AgentObservation a;
  a.id = id;
  a.kind = AgentKind::kPedestrian;
  a.s = s;
  a.d = d;
  a.length = a.width = 0.6;
  return a;
}

TEST(PlanCheck, RejectsAFailedSolverAResidualAboveItsBoundAndNonFiniteValues) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.ego.v = 10.0;
  TaskCommand t;
  t.v_ref = 10.0;
  const StepResult& r = b.step(road.o, t);
  ASSERT_EQ(r.fallback, FallbackKind::kNone) << r.fallback_reason;
  std::vector<double> z(b.trajectory().begin(), b.trajectory().end());
  PlanCheck check{PlanCheckSettings{}};
  EXPECT_TRUE(check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk).trusted);

  PlanVerdict v = check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kFailed);
  EXPECT_FALSE(v.trusted);
  EXPECT_NE(v.reason.find("solver failed"), std::string::npos) << v.reason;
  v = check.check(*b.problem(), z, 0.01, 5e3, solver::Status::kOk);
  EXPECT_FALSE(v.trusted);
  EXPECT_NE(v.reason.find("residual 5e+03"), std::string::npos) << v.reason;
  v = check.check(*b.problem(), z, 0.01, std::numeric_limits<double>::quiet_NaN(), solver::Status::kOk);
  EXPECT_FALSE(v.trusted);
  z[z.size() / 2] = std::numeric_limits<double>::infinity();
  v = check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk);
  EXPECT_FALSE(v.trusted);
  EXPECT_NE(v.reason.find("non-finite"), std::string::npos) << v.reason;

  PlanCheckSettings off;
  off.enabled = false;
  EXPECT_TRUE(PlanCheck{off}.check(*b.problem(), z, 0.01, 5e3, solver::Status::kFailed).trusted);
  off.max_residual = 0.0;
  EXPECT_THROW(PlanCheck{off}, std::invalid_argument);
}

TEST(PlanCheck, RejectsAPlanThatDrivesIntoAPredictedAgent) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.ego.v = 10.0;
  road.o.agents = {pedestrian(4, 40.0, 0.0)};
  TaskCommand t;
  t.v_ref = 10.0;
  b.step(road.o, t);
  // The plan brakes for the pedestrian 40 m ahead: it is trusted, its distance rows inside.
  std::vector<double> z(b.trajectory().begin(), b.trajectory().end());
  PlanCheck check{PlanCheckSettings{}};
  const PlanVerdict ok = check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk);
  ASSERT_TRUE(ok.trusted) << ok.reason;
  EXPECT_LT(ok.worst_violation, 0.0);
  // The same plan with the ego moved onto the pedestrian from 0.50 to 0.54 s (the check reads
  // every fifth stage: 0.50 s is the only one of them).
  const int nz = b.stage_size();
  for (int k = 50; k < 55; ++k) z[static_cast<std::size_t>(k * nz)] = 40.0;
  const PlanVerdict v = check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk);
  EXPECT_FALSE(v.trusted);
  EXPECT_NE(v.reason.find("PED(0)/distance"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("at 0.50 s"), std::string::npos) << v.reason;
  EXPECT_GT(v.worst_violation, 1.0);
  EXPECT_TRUE(v.intrusion);
}

TEST(PlanCheck, RejectsAPlanWhoseFootprintLeavesTheRoad) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;  // road edges d = ±1.75, the builder's bounds 0.15 m inside them
  road.o.ego.v = 10.0;
  TaskCommand t;
  t.v_ref = 10.0;
  b.step(road.o, t);
  std::vector<double> z(b.trajectory().begin(), b.trajectory().end());
  // From 0.50 to 0.54 s the centre at d = 1.15: the left corners (0.9 m out) 0.3 m off the road,
  // their bounds rows at 0.45: inside the 0.5 m allowed the margins of other road users.
  const int nz = b.stage_size();
  for (int k = 50; k < 55; ++k) z[static_cast<std::size_t>(k * nz + 1)] = 1.15;
  PlanCheck check{PlanCheckSettings{}};
  const PlanVerdict v = check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk);
  EXPECT_FALSE(v.trusted);
  EXPECT_NE(v.reason.find("/bounds"), std::string::npos) << v.reason;
  EXPECT_NEAR(v.worst_violation, 0.45, 0.02);
  PlanCheckSettings lenient;
  lenient.max_bounds_violation = 0.5;
  EXPECT_TRUE(PlanCheck{lenient}.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk).trusted);
  // Corners 5 cm inside the edge (d = 0.80), within the road margin, are trusted.
  for (int k = 50; k < 55; ++k) z[static_cast<std::size_t>(k * nz + 1)] = 0.80;
  EXPECT_TRUE(check.check(*b.problem(), z, 0.01, 1.0, solver::Status::kOk).trusted);
  lenient.max_bounds_violation = -1.0;
  EXPECT_THROW(PlanCheck{lenient}, std::invalid_argument);
}

TEST(MinimalRisk, BrakesInLaneWithinThePlantsLimits) {
  primitives::Config config;
  MinimalRiskSettings s;  // 4 m/s², lane centre d = 0 until a fallback latches another
  MinimalRiskManoeuvre m(s, config);
  Observation o;
  EgoObservation e;
  e.v = 12.0;
  e.d = 0.4;
  auto [ddelta, da] = m.brake_in_lane(e, o, s.deceleration, s.accel_time);
  EXPECT_DOUBLE_EQ(da, (-s.deceleration - e.a) / s.accel_time);
  EXPECT_LT(ddelta, 0.0) << "left of the lane centre: steer right";
  e.d = -0.4;
  EXPECT_GT(m.brake_in_lane(e, o, s.deceleration, s.accel_time).first, 0.0);
  e.a = 3.0;
  e.d = -3.0;
  e.v = 4.0;  // slow enough for the friction circle to allow the Stanley angle
  std::tie(ddelta, da) = m.brake_in_lane(e, o, s.deceleration, s.accel_time);
  EXPECT_DOUBLE_EQ(da, -config.limits.jerk_max);
  EXPECT_DOUBLE_EQ(ddelta, config.limits.ddelta_max);
  e = {};
  e.a = -4.0;  // standing: a small holding deceleration, no jerk into reverse
  EXPECT_DOUBLE_EQ(m.brake_in_lane(e, o, s.deceleration, s.accel_time).second, (-0.5 + 4.0) / s.accel_time);
}

/// The steering target stays inside what the friction circle leaves beside the braking target:
/// at highway speed on a wet road a heading error is corrected gently, not with a Stanley angle
/// the tyres cannot give (which turns a braking vehicle into a spin).
TEST(MinimalRisk, SteersWithinTheFrictionCircleWhileBraking) {
  primitives::Config config;
  MinimalRiskSettings s;
  s.steering_time = 1.0;  // δ̇ = δ_target − δ: the target read off the rate, below the rate limit
  MinimalRiskManoeuvre m(s, config);
  Observation o;
  EgoObservation e;
  e.v = 20.0;
  e.heading = -0.3;  // far off: Stanley alone asks for δ ≈ 0.3 (30 m/s² of lateral acceleration)
  const auto target = [&] { return m.brake_in_lane(e, o, s.deceleration, s.accel_time).first + e.delta; };
  const auto allowed = [&](double mu) {
    const double lateral = s.grip_use * std::sqrt(mu * 9.81 * mu * 9.81 - s.deceleration * s.deceleration);
    return std::atan(config.vehicle.wheelbase * lateral / (e.v * e.v));
  };
  EXPECT_NEAR(target(), allowed(s.assumed_friction), 1e-12) << "μ̂ unknown: the assumed μ";
  o.road_friction = 0.7;
  EXPECT_NEAR(target(), allowed(0.7), 1e-12);
  EXPECT_LT(target(), 0.05);
  e.v = 3.0;  // slow: the same error is corrected at the Stanley angle
  EXPECT_NEAR(target(), 0.3, 1e-9);
}

TEST(MinimalRisk, FollowsTheLastTrustedPlanForItsHoldTimeThenBrakes) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.ego.v = 10.0;
  TaskCommand t;
  t.v_ref = 10.0;
  b.step(road.o, t);
  const ocp::Problem& p = *b.problem();
  const std::vector<double> x0(b.trajectory().begin(), b.trajectory().begin() + p.nx());
  MinimalRiskSettings s;
  MinimalRiskManoeuvre m(s, primitives::Config{});
  PlanCheck check{PlanCheckSettings{}};
  std::vector<double> plan;
  for (int k = 0; k < 300; ++k) plan.insert(plan.end(), {1e-6 * k, -1e-3 * k});  // braking gently
  m.trust(plan, 2, 5.0);
  road.o.time = 5.2;
  FallbackInput f = m.input(p, check, x0, 0.01, road.o, t, {});
  EXPECT_EQ(f.kind, FallbackKind::kShiftedPlan);
  EXPECT_DOUBLE_EQ(f.ddelta, 1e-6 * 20);  // stage 20: 0.2 s after it was solved
  EXPECT_DOUBLE_EQ(f.da, -1e-3 * 20);
  EXPECT_LE(f.worst_violation, check.settings().max_violation) << "its rollout keeps every margin";
  road.o.time = 5.0 + s.hold_time + 0.01;
  f = m.input(p, check, x0, 0.01, road.o, t, {});
  EXPECT_EQ(f.kind, FallbackKind::kBrakeInLane);
  EXPECT_LT(f.da, 0.0);
}

/// Braking in lane holds the lane the ego is in when braking begins, not where it was when the
/// fallback engaged: a shifted plan may have carried it across the lane line in between.
TEST(MinimalRisk, BrakingHoldsTheLaneTheEgoIsInWhenBrakingBegins) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.ego.v = 10.0;
  road.o.d_min = -5.25;  // three lanes: centres -3.5, 0, 3.5
  road.o.d_max = 5.25;
  TaskCommand t;
  t.v_ref = 10.0;
  t.d_ref = 3.5;  // changing to the left lane
  b.step(road.o, t);
  const ocp::Problem& p = *b.problem();
  std::vector<double> x0(b.trajectory().begin(), b.trajectory().begin() + p.nx());
  const auto iy = static_cast<std::size_t>(p.index_of("ego.y"));
  MinimalRiskSettings s;
  MinimalRiskManoeuvre m(s, primitives::Config{});
  PlanCheck check{PlanCheckSettings{}};
  m.trust(std::vector<double>(600, 0.0), 2, 5.0);
  road.o.time = 5.2;  // engaged in the lane the change started from (d = 0)
  ASSERT_EQ(m.input(p, check, x0, 0.01, road.o, t, {}).kind, FallbackKind::kShiftedPlan);
  road.o.time = 5.0 + s.hold_time + 0.01;  // the shifted plan has carried it to d = 2.8
  road.o.ego.d = x0[iy] = 2.8;
  FallbackInput f = m.input(p, check, x0, 0.01, road.o, t, {});
  ASSERT_EQ(f.kind, FallbackKind::kBrakeInLane);
  EXPECT_GT(f.ddelta, 0.0) << "holds the target lane it is now in (3.5), not d = 0";
  road.o.ego.d = x0[iy] = 2.0;  // braking on: the held lane stays
  f = m.input(p, check, x0, 0.01, road.o, t, {});
  ASSERT_EQ(f.kind, FallbackKind::kBrakeInLane);
  EXPECT_GT(f.ddelta, 0.0);
}

/// One builder cycle on `o`: its problem's predicted trajectory and the initial state in it.
struct FirstCycle {
  const ocp::Problem* problem;
  std::vector<double> z, x0;
};
FirstCycle first_cycle(MpcBuilder& b, const Observation& o, const TaskCommand& t) {
  b.step(o, t);
  FirstCycle c{b.problem(), {b.trajectory().begin(), b.trajectory().end()}, {}};
  c.x0.assign(c.z.begin(), c.z.begin() + c.problem->nx());
  return c;
}

/// A copy of the predicted trajectory z (stage stride nz) in which the ego drives straight on at
/// its initial speed, inputs zero; the other blocks as predicted.
std::vector<double> keeping_speed(const ocp::Problem& p, std::vector<double> z, double dtau) {
  int ego = -1;
  for (const ocp::BlockLayout& b : p.blocks()) {
    if (b.name == primitives::kEgoBlock) ego = b.offset;
  }
  const int nz = p.nz();
  const double x0 = z[static_cast<std::size_t>(ego + primitives::ego::kX)], y0 = z[static_cast<std::size_t>(ego + primitives::ego::kY)];
  const double v0 = z[static_cast<std::size_t>(ego + primitives::ego::kV)];
  for (std::size_t k = 0; k * static_cast<std::size_t>(nz) < z.size(); ++k) {
    double* stage = z.data() + k * static_cast<std::size_t>(nz);
    for (int i = 0; i < primitives::ego::kSize; ++i) stage[ego + i] = 0.0;
    stage[ego + primitives::ego::kX] = x0 + v0 * dtau * static_cast<double>(k);
    stage[ego + primitives::ego::kY] = y0;
    stage[ego + primitives::ego::kV] = v0;
    for (int i = p.nx(); i < nz; ++i) stage[i] = 0.0;
  }
  return z;
}

/// The ego at 20 m/s with a car 6.5 m (bumper to bumper) behind it in its lane at `speed`.
StraightRoad car_close_behind(double speed) {
  StraightRoad road;
  road.o.ego.v = 20.0;
  road.o.agents = {testing::car(3, -11.0, 0.0, speed)};
  return road;
}

TEST(MinimalRisk, WithAFasterCarCloseBehindItCruisesInsteadOfBraking) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road = car_close_behind(21.0);  // closing at 1 m/s
  TaskCommand t;
  t.v_ref = 24.0;
  const FirstCycle c = first_cycle(b, road.o, t);
  const ocp::Problem& p = *c.problem;
  const std::vector<double>& x0 = c.x0;
  MinimalRiskManoeuvre m(MinimalRiskSettings{}, primitives::Config{});
  PlanCheck check{PlanCheckSettings{}};
  // Braking lets the car behind run into the ego; cruising on towards 24 m/s opens the gap.
  const double lane[1] = {0.0};
  const FallbackInput cruise = m.input(p, check, x0, 0.01, road.o, t, {}, lane);
  EXPECT_EQ(cruise.kind, FallbackKind::kCruiseToLane);
  EXPECT_GT(cruise.da, 0.0);
  // Without a lane to cruise to it brakes (the least impact speed), and under a Stop task too.
  EXPECT_NE(m.input(p, check, x0, 0.01, road.o, t, {}).kind, FallbackKind::kCruiseToLane);
  TaskCommand stop = t;
  stop.longitudinal = LongitudinalTask::kStop;
  stop.s_stop = 200.0;
  EXPECT_NE(m.input(p, check, x0, 0.01, road.o, stop, {}, lane).kind, FallbackKind::kCruiseToLane);
}

/// When every candidate runs into another vehicle, the least harm is the least closing speed, not
/// the least speed of the ego: braking in front of a faster follower only makes it hit harder.
TEST(MinimalRisk, WithAFasterCarBehindAndNoWayClearItTakesTheLeastClosingSpeed) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road = car_close_behind(26.0);  // closing at 6 m/s
  TaskCommand t;
  t.v_ref = 20.0;
  const FirstCycle c = first_cycle(b, road.o, t);
  MinimalRiskManoeuvre m(MinimalRiskSettings{}, primitives::Config{});
  PlanCheck check{PlanCheckSettings{}};
  // No lane to cruise to: braking in lane, braking hard and a plan that keeps its speed all
  // intrude; that plan meets the follower at the lowest relative speed. (The plan is written
  // here, not taken from the cold start, whose local optimum moves with rounding.)
  const std::vector<double> keep_speed = keeping_speed(*c.problem, c.z, 0.01);
  const FallbackInput f = m.input(*c.problem, check, c.x0, 0.01, road.o, t, keep_speed, {});
  EXPECT_EQ(f.kind, FallbackKind::kSolverPlan);
  EXPECT_GT(f.da, -1.0);
  // Against a pedestrian the ego's own speed still decides: standing is the least harm.
  road.o.agents = {pedestrian(4, 12.0, 0.0)};
  b.reset();
  const FirstCycle q = first_cycle(b, road.o, t);
  EXPECT_EQ(m.input(*q.problem, check, q.x0, 0.01, road.o, t, q.z, {}).kind, FallbackKind::kBrakeHard);
}

/// Half-way out of its task's lane, braking where the ego is leaves it straddling the lane beside,
/// where a car closing from behind does not stop. It brakes back into the task's lane instead.
TEST(MinimalRisk, OffItsLaneWithACarClosingBehindInTheLaneBesideItBrakesBackIntoItsLane) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.d_min = -5.25;  // two lanes: centres 0 (the task's) and −3.5
  road.o.ego.v = 15.0;
  road.o.ego.d = -1.8;
  AgentObservation block = testing::car(7, 40.0, 0.0, 0.0);  // cruising on meets it
  block.kind = AgentKind::kObstacle;
  block.length = block.width = 1.5;
  road.o.agents = {block, testing::car(8, -12.0, -3.5, 17.0)};
  TaskCommand t;
  t.v_ref = 15.0;
  const FirstCycle c = first_cycle(b, road.o, t);
  MinimalRiskManoeuvre m(MinimalRiskSettings{}, primitives::Config{});
  PlanCheck check{PlanCheckSettings{}};
  const double lane[1] = {0.0};
  const FallbackInput f = m.input(*c.problem, check, c.x0, 0.01, road.o, t, {}, lane);
  EXPECT_EQ(f.kind, FallbackKind::kBrakeToLane);
  EXPECT_LT(f.da, 0.0);
  EXPECT_GT(f.ddelta, 0.0) << "it steers to the left, back into its lane";
  // Near its lane's centre, braking in lane already holds that lane: no such candidate.
  road.o.ego.d = -0.5;
  b.reset();
  const FirstCycle q = first_cycle(b, road.o, t);
  MinimalRiskManoeuvre n(MinimalRiskSettings{}, primitives::Config{});
  EXPECT_NE(n.input(*q.problem, check, q.x0, 0.01, road.o, t, {}, lane).kind, FallbackKind::kBrakeToLane);
}

TEST(MinimalRisk, TakesOverWhenAPedestrianAppearsInFrontAndTheBuilderRecoversWhenItIsGone) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.ego.v = 10.0;
  TaskCommand t;
  t.v_ref = 10.0;
  for (int k = 0; k < 100; ++k) {
    const StepResult& r = b.step(road.o, t);
    ASSERT_EQ(r.fallback, FallbackKind::kNone) << "cycle " << k << ": " << r.fallback_reason;
    road.apply(r.ddelta, r.da, 0.01);
  }
  // A pedestrian 4 m ahead of the front bumper, out of nowhere: no plan can keep its distance.
  road.o.agents = {pedestrian(9, road.o.ego.s + 7.0, 0.0)};
  int shifted = 0, fallback = 0;
  const double v_before = road.o.ego.v;
  for (int k = 0; k < 60; ++k) {
    const StepResult& r = b.step(road.o, t);
    ASSERT_TRUE(std::isfinite(r.ddelta) && std::isfinite(r.da));
    if (k == 0) {
      EXPECT_NE(r.fallback, FallbackKind::kNone) << "the intruding plan was trusted";
      EXPECT_FALSE(r.fallback_reason.empty());
    }
    shifted += r.fallback == FallbackKind::kShiftedPlan ? 1 : 0;
    fallback += r.fallback != FallbackKind::kNone ? 1 : 0;
    road.apply(r.ddelta, r.da, 0.01);
  }
  EXPECT_GT(fallback, 20);
  EXPECT_EQ(shifted, 0) << "the plan made before the pedestrian appeared drives into it";
  EXPECT_LT(road.o.ego.v, v_before - 1.0) << "the fallback brakes";
  EXPECT_LT(std::abs(road.o.ego.d), 0.3) << "in its lane";
  // The pedestrian is gone: the builder's own plans are trusted again.
  road.o.agents.clear();
  int first_trusted = -1;
  for (int k = 0; k < 300 && first_trusted < 0; ++k) {
    const StepResult& r = b.step(road.o, t);
    if (r.fallback == FallbackKind::kNone) first_trusted = k;
    road.apply(r.ddelta, r.da, 0.01);
  }
  ASSERT_GE(first_trusted, 0) << "no trusted plan within 3 s";
  for (int k = 0; k < 100; ++k) {
    const StepResult& r = b.step(road.o, t);
    EXPECT_EQ(r.fallback, FallbackKind::kNone) << "cycle " << k << ": " << r.fallback_reason;
    road.apply(r.ddelta, r.da, 0.01);
  }
}

TEST(MinimalRisk, AfterASwerveIntoATakenLaneItCruisesBackToTheLaneItLeft) {
  MpcBuilder b{MpcBuilderSettings{}};
  StraightRoad road;
  road.o.d_min = -5.25;  // two lanes: centres 0 and −3.5
  road.o.ego.v = 15.0;
  TaskCommand keep;
  keep.v_ref = 15.0;
  for (int k = 0; k < 20; ++k) {
    const StepResult& r = b.step(road.o, keep);
    ASSERT_EQ(r.fallback, FallbackKind::kNone) << r.fallback_reason;
    road.apply(r.ddelta, r.da, 0.01);
  }
  // Swerved out to d = −2.3 and told to keep the right lane, where one car is 7.5 m ahead and a
  // faster one 8 m behind (centre to centre): braking there or holding that lane meets them.
  road.o.ego.d = -2.3;
  const double s = road.o.ego.s;
  road.o.agents = {testing::car(4, s + 7.5, -3.5, 15.0), testing::car(5, s - 8.0, -3.5, 19.0)};
  TaskCommand right = keep;
  right.d_ref = -3.5;
  int back = 0, fallback = 0;
  for (int k = 0; k < 30; ++k) {
    const StepResult& r = b.step(road.o, right);
    fallback += r.fallback != FallbackKind::kNone ? 1 : 0;
    back += r.fallback == FallbackKind::kCruiseToLane && r.ddelta > 0.0 ? 1 : 0;
    road.apply(r.ddelta, r.da, 0.01);
  }
  ASSERT_GT(fallback, 0) << "the plan into the taken lane was trusted";
  EXPECT_GT(back, 0) << "the fallback never steered back towards the lane it came from";
  EXPECT_GT(road.o.ego.d, -2.3) << "it went on into the taken lane";
}

}  // namespace
}  // namespace mpcb::builder

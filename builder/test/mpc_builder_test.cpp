// The MPC Builder with the solver, driving its own prediction model: each cycle the next state is
// row 1 of the predicted trajectory (one Euler step of the composed model under u_0), so these
// checks test the composed problems and the solver, not a plant mismatch.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "builder/mpc_builder.hpp"
#include "builder/test/test_agents.hpp"
#include "primitives/ego_state.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder {
namespace {

namespace ego = primitives::ego;

/// Moves the observation one control period along the builder's own prediction.
void advance(const MpcBuilder& b, Observation& o, double period) {
  const auto z = b.trajectory();
  const int nz = b.stage_size();
  const double dt = b.problem()->horizon().dt;
  // Rows are Δτ apart; the period is a whole number of rows here (10 ms = 1 row).
  const int row = static_cast<int>(std::lround(period / dt));
  const double* x = z.data() + static_cast<std::ptrdiff_t>(row) * nz;
  o.ego.s = x[ego::kX];
  o.ego.d = x[ego::kY];
  o.ego.heading = x[ego::kTheta];
  o.ego.v = x[ego::kV];
  o.ego.a = x[ego::kA];
  o.ego.delta = x[ego::kDelta];
  o.ego.vy = x[ego::kVy];
  o.ego.yaw_rate = x[ego::kR];
  for (AgentObservation& a : o.agents) {
    a.s += a.vs * period;
    a.d += a.vd * period;
  }
  o.time += period;
}

using testing::car;

TEST(MpcBuilder, LaneChangeBesideAParallelVehicleWaitsForTheGapThenMergesClearOfIt) {
  MpcBuilder b{MpcBuilderSettings{}};
  Observation o;
  o.ego.v = 20.0;
  o.d_min = -1.75;
  o.d_max = 5.25;
  // Right beside the ego in the target lane, 3 m/s slower than the ego's reference: gap
  // acceptance keeps the ego in its lane until it is far enough ahead (builder/gap_acceptance.hpp).
  o.agents = {car(7, 1.0, 3.5, 17.0)};
  TaskCommand t;
  t.lateral = LateralTask::kLaneChange;
  t.d_ref = 3.5;
  t.v_ref = 20.0;
  double worst = 1e9;
  int waited = 0;
  for (int k = 0; k < 2000; ++k) {
    const StepResult& r = b.step(o, t);
    ASSERT_EQ(r.status, solver::Status::kOk) << "cycle " << k;
    if (r.waiting_for_gap) {
      ++waited;
      EXPECT_LT(std::abs(o.ego.d), 0.5) << "waiting, the ego keeps its lane (cycle " << k << ")";
    }
    advance(b, o, 0.01);
    // Overlap of the footprints is what must never happen; check the true rectangles' gap.
    const double ds = std::abs(o.ego.s - o.agents[0].s), dd = std::abs(o.ego.d - o.agents[0].d);
    EXPECT_FALSE(ds < 4.5 && dd < 1.8) << "footprints overlap at cycle " << k;
    worst = std::min(worst, ds > 4.5 ? 1e9 : dd - 1.8);
  }
  EXPECT_GT(waited, 100);            // the car beside closed the gap at first
  EXPECT_NEAR(o.ego.d, 3.5, 0.2);    // merged into the target lane
  EXPECT_GT(o.ego.s - o.agents[0].s, 4.5 + 10.0);  // ahead of the other car, with room
  EXPECT_GT(worst, 0.0);
}

TEST(MpcBuilder, StopPrimitiveStopsAtTheLine) {
  MpcBuilder b{MpcBuilderSettings{}};
  Observation o;
  o.ego.v = 5.0;
  TaskCommand t;
  t.longitudinal = LongitudinalTask::kStop;
  t.s_stop = 25.0;
  for (int k = 0; k < 1500; ++k) {
    ASSERT_EQ(b.step(o, t).status, solver::Status::kOk) << "cycle " << k;
    advance(b, o, 0.01);
  }
  // Front bumper: the CG is the footprint centre, 2.25 m behind it (commit b1b14a6).
  const double front = o.ego.s + MpcBuilderSettings{}.primitives.vehicle.cg_to_front();
  EXPECT_LT(std::abs(o.ego.v), 0.05);
  EXPECT_LE(front, t.s_stop);
  EXPECT_NEAR(front, t.s_stop, 0.3);
}

/// On a road of known friction μ̂ the longitudinal primitive's acceleration bounds are the
/// configured limits cut to ±μ̂ g, every cycle (the same cached problem on a dry road gets the
/// limits back), and its friction circle has the radius grip_use μ̂ g; unknown friction (0)
/// leaves the limits and the circle of μ̂ = 1.
TEST(MpcBuilder, RoadFrictionCutsTheAccelerationBounds) {
  MpcBuilder b{MpcBuilderSettings{}};
  const primitives::LimitsConfig limits = MpcBuilderSettings{}.primitives.limits;
  Observation o;
  o.ego.v = 10.0;
  TaskCommand t;
  t.v_ref = 10.0;
  const auto bounds = [&] {
    const ocp::Problem& p = *b.problem();
    const std::string cs = primitives::kCs;
    return std::pair{p.parameters()[static_cast<std::size_t>(p.parameter_index(cs + ".a_min"))],
                     p.parameters()[static_cast<std::size_t>(p.parameter_index(cs + ".a_max"))]};
  };
  const auto grip = [&] {
    const ocp::Problem& p = *b.problem();
    return p.parameters()[static_cast<std::size_t>(p.parameter_index(std::string(primitives::kCs) + ".grip"))];
  };
  ASSERT_EQ(b.step(o, t).status, solver::Status::kOk);
  EXPECT_EQ(bounds(), std::pair(limits.a_min, limits.a_max));
  EXPECT_DOUBLE_EQ(grip(), limits.grip_use * 9.81);
  o.road_friction = 0.2;  // 1.96 m/s² either way: both limits cut
  ASSERT_EQ(b.step(o, t).status, solver::Status::kOk);
  EXPECT_DOUBLE_EQ(bounds().first, -0.2 * 9.81);
  EXPECT_DOUBLE_EQ(bounds().second, 0.2 * 9.81);
  EXPECT_DOUBLE_EQ(grip(), limits.grip_use * 0.2 * 9.81);
  o.road_friction = 0.5;  // 4.905: a_max (3) stays
  ASSERT_EQ(b.step(o, t).status, solver::Status::kOk);
  EXPECT_EQ(bounds(), std::pair(-0.5 * 9.81, limits.a_max));
  o.road_friction = 1.0;
  ASSERT_EQ(b.step(o, t).status, solver::Status::kOk);
  EXPECT_EQ(bounds(), std::pair(limits.a_min, limits.a_max));
}

TEST(MpcBuilder, SwitchingKbmAndDbmKeepsTheResidualBounded) {
  MpcBuilder b{MpcBuilderSettings{}};
  Observation o;
  o.ego.v = 4.0;
  TaskCommand t;
  t.v_ref = 7.0;
  std::vector<std::string> models;
  double worst = 0.0;
  for (int k = 0; k < 800; ++k) {
    if (k == 400) t.v_ref = 3.0;  // and back down through the threshold
    const StepResult& r = b.step(o, t);
    ASSERT_EQ(r.status, solver::Status::kOk) << "cycle " << k;
    if (models.empty() || models.back() != r.set_summary) models.push_back(r.set_summary);
    if (k > 20) worst = std::max(worst, r.residual);
    advance(b, o, 0.01);
  }
  EXPECT_EQ(models, (std::vector<std::string>{"{KBM, LK, CS}", "{DBM, LK, CS}", "{KBM, LK, CS}"}));
  EXPECT_LT(worst, 1.0);
}

TEST(MpcBuilder, BadObservationsAndTasksAreErrors) {
  MpcBuilder b{MpcBuilderSettings{}};
  Observation o;
  o.ego.v = 5.0;
  TaskCommand t;
  t.v_ref = 5.0;
  o.ego.d = std::nan("");
  EXPECT_THROW(b.step(o, t), std::invalid_argument);
  o.ego.d = 0.0;
  t.longitudinal = LongitudinalTask::kAdaptiveCruise;
  t.lead_id = 3;
  EXPECT_THROW(b.step(o, t), std::invalid_argument);
  t = TaskCommand{};
  t.v_ref = 5.0;
  t.pass_d = std::numeric_limits<double>::infinity();
  EXPECT_THROW(b.step(o, t), std::invalid_argument);
  t.pass_d = std::nan("");  // no side given
  EXPECT_EQ(b.step(o, t).status, solver::Status::kOk);
}

/// An Avoid task on the centre line of three free lanes: the builder passes on the left and
/// gives Avoid that lane's centre as its lateral reference (q_y_pass); with the left lane taken
/// beside the ego, no side (q_y 0, Table I's Avoid), and the ego still keeps clear of both.
TEST(MpcBuilder, AvoidOnTheSaddleGetsTheFreeSidesLaneCentreAsItsReference) {
  const MpcBuilderSettings settings;
  const auto run = [&](bool left_taken) {
    MpcBuilder b{settings};
    Observation o;
    o.ego.s = 50.0;
    o.ego.v = 10.0;
    o.d_min = -5.25;
    o.d_max = 5.25;
    AgentObservation obstacle = car(1, 90.0, 0.0, 0.0);
    obstacle.kind = AgentKind::kObstacle;
    o.agents = {obstacle};
    if (left_taken) o.agents.push_back(car(2, 51.0, 3.5, 10.0));
    TaskCommand t;
    t.lateral = LateralTask::kAvoid;
    t.avoid_id = 1;
    t.v_ref = 10.0;
    EXPECT_EQ(b.step(o, t).status, solver::Status::kOk);
    const ocp::Problem& p = *b.problem();
    const auto param = [&](const std::string& name) {
      return p.parameters()[static_cast<std::size_t>(p.parameter_index(std::string(primitives::kAvoid) + "." + name))];
    };
    return std::pair{param("q_y"), param("y_ref")};
  };
  const auto [q_free, y_free] = run(false);
  EXPECT_DOUBLE_EQ(q_free, settings.primitives.avoid.q_y_pass);
  EXPECT_DOUBLE_EQ(y_free, 3.5);
  EXPECT_DOUBLE_EQ(run(true).first, 0.0);
}

/// engage() is the first cycle's cold start done before the clock: a builder that engaged on
/// the first observation then drives exactly as one whose first step() initialised itself, and
/// no cycle after it evaluates more than the solver's budget.
TEST(MpcBuilder, EngagedBuilderDrivesLikeOneInitialisedInItsFirstStepAndKeepsTheBudget) {
  Observation o;
  o.ego.v = 12.0;
  o.ego.d = 0.4;
  o.d_min = -1.75;
  o.d_max = 5.25;
  o.agents = {car(3, 25.0, 0.0, 9.0), car(4, -15.0, 3.5, 14.0)};
  TaskCommand t;
  t.v_ref = 14.0;
  MpcBuilder engaged{MpcBuilderSettings{}}, plain{MpcBuilderSettings{}};
  const solver::InitializeReport init = engaged.engage(o, t);
  EXPECT_GT(init.newton_iterations, 0);
  EXPECT_TRUE(init.converged);
  const int budget = MpcBuilderSettings{}.solver.evaluation_budget;
  ASSERT_GT(budget, 0);
  Observation oe = o, op = o;
  for (int k = 0; k < 300; ++k) {
    const StepResult re = engaged.step(oe, t);
    const StepResult rp = plain.step(op, t);
    ASSERT_EQ(re.ddelta, rp.ddelta) << "cycle " << k;
    ASSERT_EQ(re.da, rp.da) << "cycle " << k;
    EXPECT_LE(re.evaluations, budget) << "cycle " << k;
    EXPECT_GE(re.evaluations, 1) << "cycle " << k;  // at least the continuation step's linearisation
    advance(engaged, oe, 0.01);
    advance(plain, op, 0.01);
  }
}

/// A vehicle observed braking is predicted braking (PV's parameter `braking`), one keeping its
/// speed or barely slowing at constant velocity; so is a braking one whose config says so.
TEST(MpcBuilder, AVehicleObservedBrakingIsPredictedBraking) {
  const auto braking_of = [](double acceleration, bool predict) {
    MpcBuilderSettings settings;
    settings.primitives.pv.predict_braking = predict;
    MpcBuilder b{settings};
    Observation o;
    o.ego.v = 10.0;
    AgentObservation lead = car(3, 30.0, 0.0, 9.0);
    lead.acceleration = acceleration;
    o.agents = {lead};
    TaskCommand t;
    t.v_ref = 10.0;
    b.step(o, t);
    const ocp::Problem& p = *b.problem();
    if (!predict) {
      EXPECT_THROW(p.parameter_index("PV(0).braking"), std::exception) << "Table I's PV has none";
      return 0.0;
    }
    return p.parameters()[static_cast<std::size_t>(p.parameter_index("PV(0).braking"))];
  };
  EXPECT_EQ(braking_of(-4.0, true), -4.0);
  EXPECT_EQ(braking_of(-0.3, true), 0.0) << "a steady drive's wobble";
  EXPECT_EQ(braking_of(1.5, true), 0.0) << "speeding up is not predicted on";
  braking_of(-4.0, false);
}

/// A cached problem is reused while the agents' distance order changes; every instance's
/// parameters and block follow its own agent (a pedestrian's radius is half its width, a
/// crossing vehicle's length its own), whichever kind is nearer this cycle.
TEST(MpcBuilder, ParametersOfACachedProblemFollowEachInstancesOwnAgent) {
  MpcBuilder b{MpcBuilderSettings{}};
  Observation o;
  o.ego.v = 6.0;
  AgentObservation walker = car(5, 12.0, 2.5, 0.0);
  walker.kind = AgentKind::kPedestrian;
  walker.length = walker.width = 0.8;
  AgentObservation crossing = car(9, 20.0, 6.0, 0.0);
  crossing.heading = -1.5;
  crossing.vd = -8.0;
  crossing.length = 5.2;
  crossing.width = 2.0;
  TaskCommand t;
  t.v_ref = 6.0;
  for (const double crossing_s : {20.0, 8.0}) {  // the pedestrian nearer, then the vehicle
    crossing.s = crossing_s;
    o.agents = {walker, crossing};
    const StepResult& r = b.step(o, t);
    ASSERT_EQ(r.set_summary, "{DBM, LK, CS, CV, PED}");
    const ocp::Problem& p = *b.problem();
    EXPECT_EQ(p.parameters()[static_cast<std::size_t>(p.parameter_index("PED(0).radius"))], 0.4);
    EXPECT_EQ(p.parameters()[static_cast<std::size_t>(p.parameter_index("CV(0).length"))], 5.2);
    EXPECT_EQ(p.parameters()[static_cast<std::size_t>(p.parameter_index("CV(0).width"))], 2.0);
    for (const PredictedBlock& pb : r.blocks) {
      if (pb.block == "ped/0") {
        EXPECT_EQ(pb.track_id, 5);
      }
      if (pb.block == "cv/0") {
        EXPECT_EQ(pb.track_id, 9);
      }
    }
    EXPECT_EQ(b.trajectory()[static_cast<std::size_t>(p.index_of("cv/0.x"))], crossing_s);
  }
}

/// reset() starts a new drive: a builder that drove one drive and was reset drives the next
/// exactly like a fresh builder.
TEST(MpcBuilder, ResetBuilderDrivesLikeAFreshOne) {
  Observation start;
  start.ego.v = 12.0;
  start.d_min = -1.75;
  start.d_max = 5.25;
  start.agents = {car(3, 25.0, 0.0, 9.0), car(4, -15.0, 3.5, 14.0)};
  TaskCommand lane_change;
  lane_change.lateral = LateralTask::kLaneChange;
  lane_change.d_ref = 3.5;
  lane_change.v_ref = 14.0;
  MpcBuilder used{MpcBuilderSettings{}}, fresh{MpcBuilderSettings{}};
  Observation o = start;
  TaskCommand slow;
  slow.v_ref = 4.0;  // through the KBM/DBM switch: the ego-model rule keeps state
  for (int k = 0; k < 300; ++k) {
    used.step(o, k < 150 ? lane_change : slow);
    advance(used, o, 0.01);
  }
  used.reset();
  Observation ou = start, of = start;
  for (int k = 0; k < 300; ++k) {
    const StepResult ru = used.step(ou, lane_change);
    const StepResult rf = fresh.step(of, lane_change);
    ASSERT_EQ(ru.ddelta, rf.ddelta) << "cycle " << k;
    ASSERT_EQ(ru.da, rf.da) << "cycle " << k;
    ASSERT_EQ(ru.signature, rf.signature) << "cycle " << k;
    ASSERT_EQ(ru.waiting_for_gap, rf.waiting_for_gap) << "cycle " << k;
    advance(used, ou, 0.01);
    advance(fresh, of, 0.01);
  }
}

/// The stall watch discards a plan that stands under a constant-speed task. Held by a stopped
/// car ahead (the follow rule off, so the task stays constant speed), the new plan stands as
/// well: the discards cost no more than the cycle's budget and never move the ego into the car;
/// once the car drives off, so does the ego, and the discards stop.
TEST(MpcBuilder, DiscardedPlansOfAnEgoHeldByAStoppedCarStandAgainWithinTheBudget) {
  MpcBuilderSettings s;
  s.gap_acceptance.follow.enabled = false;
  MpcBuilder b{s};
  Observation o;
  o.ego.v = 0.0;
  o.agents = {testing::car(3, 6.8, 0.0, 0.0)};  // 2.3 m bumper to bumper: as close as the barrier lets it
  TaskCommand t;
  t.v_ref = 10.0;
  std::vector<double> discarded;
  double closest = 1e9;
  for (int k = 0; k < 1200; ++k) {
    if (k == 700) o.agents[0].vs = 8.0;
    const StepResult& r = b.step(o, t);
    ASSERT_EQ(r.status, solver::Status::kOk) << "cycle " << k;
    EXPECT_LE(r.evaluations, s.solver.evaluation_budget) << "cycle " << k;
    if (r.plan_discarded) discarded.push_back(o.time);
    advance(b, o, 0.01);
    closest = std::min(closest, o.agents[0].s - o.ego.s - 4.5);
  }
  ASSERT_GE(discarded.size(), 2u) << "the ego stood behind the car from the start";
  EXPECT_LT(discarded.front(), 2.5);
  EXPECT_LT(discarded.back(), 7.0);  // none once the car had left
  EXPECT_GT(closest, 0.5);
  EXPECT_GT(o.ego.v, 3.0);
}

}  // namespace
}  // namespace mpcb::builder

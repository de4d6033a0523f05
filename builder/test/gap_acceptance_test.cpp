#include "builder/gap_acceptance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "builder/aggregator.hpp"
#include "builder/test/test_agents.hpp"

namespace mpcb::builder {
namespace {

using testing::car;

constexpr double kFront = 2.25;  // ego centre to front bumper

// The ego at s = 50, d = 0, 5 m/s on a CS task at 5 m/s, with the default settings.
struct EgoCruising : ::testing::Test {
  Observation obs;
  TaskCommand task;
  GapAcceptance gap{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  EgoCruising() {
    obs.ego.s = 50.0;
    obs.ego.v = 5.0;
    task.v_ref = 5.0;
  }
};

// One zone at s ∈ [60, 70]: at 5 m/s the ego is inside from t = 2 s to t = 4 s, so with the
// default safety times (1 s before, 1.5 s after) it needs the zone free over [1, 5.5] s.
struct OneZone : EgoCruising {
  OneZone() { obs.conflict_zones.push_back({60.0, 70.0, {}}); }
  void occupy(double from, double to) { obs.conflict_zones[0].occupancy.push_back({9, from, to}); }
};

TEST_F(OneZone, FreeZoneKeepsTheTask) {
  const TaskCommand& t = gap.apply(obs, task);
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_FALSE(gap.yielding());
}

TEST_F(OneZone, OccupiedDuringThePassageYieldsBeforeTheZone) {
  occupy(3.0, 3.5);
  const TaskCommand& t = gap.apply(obs, task);
  EXPECT_TRUE(gap.yielding());
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kStop);
  // The bumper line of an ego centre stop_margin (0.5 m) before s_enter.
  EXPECT_DOUBLE_EQ(t.s_stop, 60.0 - 0.5 + kFront);
  EXPECT_EQ(t.lateral, task.lateral);
}

TEST_F(OneZone, SafetyTimesOnBothSides) {
  occupy(5.4, 6.0);  // within 1.5 s after the ego leaves at 4 s
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  gap.reset();
  obs.conflict_zones[0].occupancy = {{9, 5.6, 6.0}};  // after it
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  obs.conflict_zones[0].occupancy = {{9, 0.0, 1.1}};  // within 1 s before it enters at 2 s
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  gap.reset();
  obs.conflict_zones[0].occupancy = {{9, 0.0, 0.9}};  // cleared before
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(OneZone, FromAStandstillTheEgoNeedsALongerGap) {
  // From 0 m/s at 1 m/s² to 5 m/s: 12.5 m in 5 s, then 7.5 m more: leaves s = 70 at 6.5 s; at
  // 5 m/s it leaves at 4 s, and the zone must be free until 5.5 s (5.95 s while yielding).
  obs.ego.v = 0.0;
  occupy(5.7, 6.0);
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  obs.ego.v = 5.0;
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop)
      << "yielding: the gap must be free for 1.3 × the safety times";
  gap.reset();
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(OneZone, CommittedWhenItCannotStopComfortablyOrIsPastTheWaitingPoint) {
  occupy(3.0, 3.5);
  obs.ego.v = 15.0;  // 9.5 m to the waiting point needs 11.8 m/s² > 3
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  obs.ego.v = 1.0;
  obs.ego.s = 59.6;  // past s_enter − stop_margin
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  obs.ego.s = 71.0;  // left the zone
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(OneZone, ZonesWithoutRoomBetweenAreEnteredOnlyWhenAllAreFree) {
  // A second zone from s = 70.5 (less than join_gap 1 m after the first): occupied while the ego
  // would be in it, so it waits before the first.
  obs.conflict_zones.push_back({70.5, 75.0, {{4, 4.0, 4.5}}});
  EXPECT_EQ(gap.apply(obs, task).s_stop, 60.0 - 0.5 + kFront);
  // With room to wait between them, the first is entered; the second is decided later.
  obs.conflict_zones[1].s_enter = 80.0;
  obs.conflict_zones[1].s_exit = 85.0;
  obs.conflict_zones[1].occupancy = {{4, 6.0, 6.5}};
  gap.reset();
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

// No zone on the map; a pedestrian (r = 0.3 m) 12 m ahead, 4 m to the left. Its corridor is the
// ego's 1.8 m grown by 0.5 m each side: |d| < 1.4 + 0.3 while the pedestrian's centre is in it.
struct CrossingPedestrian : EgoCruising {
  void walker(double d, double vd, double vs = 0.0) {
    AgentObservation p;
    p.id = 3;
    p.kind = AgentKind::kPedestrian;
    p.s = 62.0;
    p.d = d;
    p.vs = vs;
    p.vd = vd;
    p.length = p.width = 0.6;
    obs.agents = {p};
  }
};

TEST_F(CrossingPedestrian, WalkingAcrossTheEgosPathMakesItYieldBeforeThePedestriansTrack) {
  // In the corridor from 2.3 s to 5.7 s; the ego's footprint meets its track for ego centres in
  // [62 − 0.8 − 2.25, 62 + 0.8 + 2.25] = [58.95, 65.05], which it would pass at 5 m/s from 1.8 s
  // to 3.0 s: it stops with its centre 0.5 m before.
  walker(4.0, -1.0);
  const TaskCommand& t = gap.apply(obs, task);
  EXPECT_TRUE(gap.yielding());
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(t.s_stop, 58.95 - 0.5 + kFront, 1e-9);
  // Once it has crossed (and is walking away), the ego goes.
  walker(-2.0, -1.0);
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(CrossingPedestrian, OnePausedInTheCorridorHoldsItsPlace) {
  // Seen crossing, then standing 0.5 m right of the ego's line: it may walk on or back at any
  // moment, so the ego waits before its place (ego centres in [62 − 0.8 − 2.25, ...]) and goes
  // only once it has walked out of the corridor.
  walker(2.0, -1.0);
  ASSERT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  walker(-0.5, 0.0);
  const TaskCommand& t = gap.apply(obs, task);
  ASSERT_EQ(t.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(t.s_stop, 58.95 - 0.5 + kFront, 1e-9);
  EXPECT_TRUE(gap.yielding());
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop) << "still standing there";
  walker(-2.5, -1.0);  // walked on, out of the corridor
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  walker(-0.5, 0.0);   // and standing in it again: not one that paused while crossing any more
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  // Never seen crossing (standing there from the start), or with the rule off: the PED rows'
  // business, no zone.
  GapAcceptance fresh(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  EXPECT_EQ(fresh.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  GapAcceptanceSettings off;
  off.zones.paused_crossers = false;
  GapAcceptance without(off, kFront, 4.5, 1.8);
  walker(2.0, -1.0);
  ASSERT_EQ(without.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  walker(-0.5, 0.0);
  EXPECT_EQ(without.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(CrossingPedestrian, OnePausedShortOfTheCorridorOnItsWayAcrossHoldsItsPlace) {
  // Seen walking towards the ego's line, then standing 2 m left of it, 0.3 m outside the
  // corridor: it may walk on into it at any moment, so the ego waits before its place.
  walker(4.0, -1.0);
  ASSERT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  walker(2.0, 0.0);
  const TaskCommand& t = gap.apply(obs, task);
  ASSERT_EQ(t.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(t.s_stop, 58.95 - 0.5 + kFront, 1e-9);
  // Paused 2.8 m outside the corridor, beyond keep_clear_reach (2.5 m): no zone.
  GapAcceptance far(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  walker(5.0, -1.0);
  ASSERT_EQ(far.apply(obs, task).longitudinal, LongitudinalTask::kStop);
  walker(4.5, 0.0);
  EXPECT_EQ(far.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  // One that has crossed and stands beside the corridor on the far side: no zone either.
  GapAcceptance crossed(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  walker(-2.5, -1.0);
  ASSERT_EQ(crossed.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  walker(-2.0, 0.0);
  EXPECT_EQ(crossed.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(CrossingPedestrian, OnlyAPedestrianOnItsWayAcrossInTimeCounts) {
  walker(4.0, 1.0);  // walking away from the road
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  walker(4.0, 0.0, 1.2);  // walking along it
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  walker(9.0, -1.0);  // in the corridor from 7.3 s: the ego has passed its track by 3.0 + 1.5 s
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  walker(4.0, -1.0);
  obs.agents[0].kind = AgentKind::kVehicle;  // vehicles cross where the map has a zone
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  GapAcceptanceSettings off;
  off.zones.crossing_pedestrians = false;
  GapAcceptance without(off, kFront, 4.5, 1.8);
  walker(4.0, -1.0);
  EXPECT_EQ(without.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);
}

// The walker of WalkingAcrossTheEgosPath... makes the ego wait with its centre at 58.45 (its
// footprint over [56.2, 60.7] along the line); a pedestrian standing at the kerb beside that
// footprint could set off across the ego's side.
TEST_F(CrossingPedestrian, WaitingItKeepsClearOfTheWayAcrossOfAPedestrianStandingBeside) {
  walker(4.0, -1.0);
  AgentObservation standing = obs.agents[0];
  standing.id = 4;
  standing.s = 59.0;
  standing.d = -3.3;  // 1.6 m beside the corridor (|d| < 1.4 + its 0.3 m)
  standing.vd = 0.0;
  obs.agents.push_back(standing);
  // Its way across meets the footprint for ego centres in [59 − 0.8 − 2.25, 59 + 0.8 + 2.25]:
  // the ego waits 0.5 m before 55.95.
  const TaskCommand& t = gap.apply(obs, task);
  ASSERT_EQ(t.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(t.s_stop, 55.95 - 0.5 + kFront, 1e-9);
  // Beyond the reach, walking along, or with the rule off: the wait the crossing walker sets.
  for (const auto& [d, vs, on] : {std::tuple{-5.0, 0.0, true}, std::tuple{-3.3, 1.0, true}, std::tuple{-3.3, 0.0, false}}) {
    obs.agents[1].d = d;
    obs.agents[1].vs = vs;
    GapAcceptanceSettings settings;
    settings.zones.keep_clear = on;
    GapAcceptance other(settings, kFront, 4.5, 1.8);
    EXPECT_NEAR(other.apply(obs, task).s_stop, 58.95 - 0.5 + kFront, 1e-9) << d << " " << vs << " " << on;
  }
  // Past the place 0.5 m before the way (55.45) but able to stop at 3 m/s² before the way itself
  // (its centre's margin given up, from 56.45): it waits as soon as it can, at 55.6 + 1/6.
  obs.agents[1].d = -3.3;
  obs.agents[1].vs = 0.0;
  obs.ego.s = 55.6;
  obs.ego.v = 1.0;
  GapAcceptance soon(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  const TaskCommand& n = soon.apply(obs, task);
  ASSERT_EQ(n.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(n.s_stop, 55.6 + 1.0 / 6.0 + kFront, 1e-9);
  // Too fast to stop before the way across at 3 m/s²: it waits where it would have.
  obs.ego.s = 54.0;
  obs.ego.v = 4.5;
  GapAcceptance late(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  const TaskCommand& l = late.apply(obs, task);
  ASSERT_EQ(l.longitudinal, LongitudinalTask::kStop);
  EXPECT_NEAR(l.s_stop, 58.95 - 0.5 + kFront, 1e-9);
}

TEST_F(OneZone, AStopTaskAndADisabledRuleArePassedThrough) {
  occupy(3.0, 3.5);
  task.longitudinal = LongitudinalTask::kStop;
  task.s_stop = 100.0;
  EXPECT_DOUBLE_EQ(gap.apply(obs, task).s_stop, 100.0);
  GapAcceptanceSettings off;
  off.zones.enabled = false;
  GapAcceptance disabled(off, kFront, 4.5, 1.8);
  task.longitudinal = LongitudinalTask::kConstantSpeed;
  EXPECT_EQ(disabled.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

GapAcceptanceSettings switched_off() {
  GapAcceptanceSettings off;
  off.enabled = false;
  return off;
}

/// The merge judged as closing on a slower vehicle ahead at the ego's own speed throughout.
GapAcceptanceSettings closing_at_own_speed() {
  GapAcceptanceSettings s;
  s.lane_change.merge_deceleration = 0.0;
  return s;
}

TEST_F(OneZone, SwitchedOffPassesTheTaskWhereItWouldYield) {
  occupy(3.0, 3.5);
  ASSERT_EQ(gap.apply(obs, task).longitudinal, LongitudinalTask::kStop);  // on: it yields
  GapAcceptance off(switched_off(), kFront, 4.5, 1.8);
  const TaskCommand& t = off.apply(obs, task);
  EXPECT_FALSE(off.yielding());
  EXPECT_EQ(t.longitudinal, task.longitudinal);
  EXPECT_EQ(t.v_ref, task.v_ref);
  EXPECT_EQ(t.lateral, task.lateral);
}

// The ego in lane 0 (d = 0) at 20 m/s after a lane keep there; a lane change to d = −3.5 at
// 22 m/s. Over the 3 s merge (2 m/s², at most +3 m/s) it averages 20 + min(2, 3) = 22 m/s.
struct LaneChange : ::testing::Test {
  Observation obs;
  TaskCommand keep, change;
  GapAcceptance gap{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  LaneChange() {
    obs.ego.s = 100.0;
    obs.ego.v = 20.0;
    keep.v_ref = 20.0;
    change.lateral = LateralTask::kLaneChange;
    change.d_ref = -3.5;
    change.v_ref = 22.0;
    gap.apply(obs, keep);  // the lane it starts from
  }
};

TEST_F(LaneChange, AnEmptyTargetLanePassesTheCommand) {
  const TaskCommand& t = gap.apply(obs, change);
  EXPECT_FALSE(gap.waiting_for_gap());
  EXPECT_EQ(t.lateral, LateralTask::kLaneChange);
  EXPECT_DOUBLE_EQ(t.d_ref, -3.5);
}

TEST_F(LaneChange, ACarAlongsideKeepsTheLaneAndFollowsTheVehicleAhead) {
  obs.agents = {car(1, 101.0, -3.5, 20.0), car(2, 130.0, 0.0, 15.0), car(3, 160.0, 0.2, 15.0)};
  const TaskCommand& t = gap.apply(obs, change);
  EXPECT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(t.lateral, LateralTask::kLaneKeep);
  EXPECT_DOUBLE_EQ(t.d_ref, 0.0);
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_EQ(t.lead_id, 2);  // the nearest ahead in the ego's lane, not the target lane's car
  EXPECT_DOUBLE_EQ(t.gap, 20.0);
  obs.agents = {car(1, 101.0, -3.5, 20.0)};
  EXPECT_EQ(gap.apply(obs, change).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST_F(LaneChange, SwitchedOffChangesLaneBesideACar) {
  obs.agents = {car(1, 101.0, -3.5, 20.0), car(2, 130.0, 0.0, 15.0)};
  ASSERT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));  // on: it keeps its lane
  GapAcceptance off(switched_off(), kFront, 4.5, 1.8);
  off.apply(obs, keep);
  const TaskCommand& t = off.apply(obs, change);
  EXPECT_FALSE(off.waiting_for_gap());
  EXPECT_EQ(t.lateral, LateralTask::kLaneChange);
  EXPECT_DOUBLE_EQ(t.d_ref, -3.5);
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_DOUBLE_EQ(t.v_ref, 22.0);
}

TEST_F(LaneChange, GapsCountTheClosingSpeedOverTheMerge) {
  // Behind by 20 m centre to centre (15.5 m bumper gap); needed: 3 m + 0.3 s × its speed.
  obs.agents = {car(1, 80.0, -3.5, 22.0)};  // same speed: 15.5 ≥ 9.6
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  gap.reset();
  gap.apply(obs, keep);
  obs.agents = {car(1, 80.0, -3.5, 25.0)};  // closes 3 m/s: 15.5 − 9 = 6.5 < 10.5
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  // Ahead by 20 m: needed 3 + 0.3 s × 22 = 9.6 m at the end of the merge.
  gap.reset();
  gap.apply(obs, keep);
  obs.agents = {car(1, 120.0, -3.5, 22.5)};  // opens: 17 ≥ 9.6
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  // Closing 4 m/s (from the ego's 20) on a car at 16: braking to its speed at 2 m/s² over the
  // merge closes 16 / 4 = 4 m: 11.5 ≥ 9.6.
  obs.agents = {car(1, 120.0, -3.5, 16.0)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  // Closing 7 m/s: braking 2 m/s² × 3 s matches only 6 m/s of it; 21 − 9 = 12 m closed: 3.5 < 9.6.
  obs.agents = {car(1, 120.0, -3.5, 13.0)};
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  // Assumed to close at its own speed (merge_deceleration 0): 3 m/s × 3 s = 9 m, 6.5 < 9.6.
  GapAcceptance closing(closing_at_own_speed(), kFront, 4.5, 1.8);
  closing.apply(obs, keep);
  obs.agents = {car(1, 120.0, -3.5, 17.0)};
  EXPECT_TRUE((closing.apply(obs, change), closing.waiting_for_gap()));
}

TEST_F(LaneChange, BehindAFasterVehicleTheMergeDoesNotCloseOnIt) {
  // 11 m bumper gap to a car at 21 m/s, the ego at 20: the merge towards 22 m/s would close 3 m
  // (8 < 9.6 needed) if the ego sped past the car's speed; behind it the follow rule holds it
  // at that speed, so the gap stays 11 m and it goes.
  obs.agents = {car(1, 115.5, -3.5, 21.0)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  // Faster than the car now (ego 23 m/s, slowing to 22 over the merge): closing on it at its own
  // speed, 1 m/s × 3 s: 8 < 9.6.
  GapAcceptance closing(closing_at_own_speed(), kFront, 4.5, 1.8);
  obs.ego.v = 23.0;
  closing.apply(obs, keep);
  EXPECT_TRUE((closing.apply(obs, change), closing.waiting_for_gap()));
  // Braking to the car's speed instead (the default): 1² / 4 = 0.25 m closed, 10.75 ≥ 9.6.
  gap.reset();
  gap.apply(obs, keep);
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
}

TEST_F(LaneChange, WaitingNeedsTheLargerGapToGo) {
  obs.agents = {car(1, 84.5, -3.5, 22.0)};  // 11 m: ≥ 9.6 but < 1.3 × 9.6 = 12.48
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  obs.agents = {car(1, 101.0, -3.5, 22.0)};  // closed: wait
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  obs.agents = {car(1, 84.5, -3.5, 22.0)};   // the same 11 m no longer suffices while waiting
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  obs.agents[0].s = 82.0;                    // 13.5 m ≥ 12.48
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
}

TEST_F(LaneChange, CommittedOnceTheEgoHasLeftItsLane) {
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  obs.ego.d = -0.6;
  obs.agents = {car(1, 101.0, -3.5, 20.0)};  // a car appears alongside
  EXPECT_EQ(gap.apply(obs, change).lateral, LateralTask::kLaneChange);
  EXPECT_FALSE(gap.waiting_for_gap());
}

TEST_F(LaneChange, ASqueezeBetweenASlowerLeaderAndAFasterFollowerIsNoGap) {
  // Each gap alone is wide enough; at the end of the merge the ego is between them (the leader
  // at 220 m, the ego at 166 m, the follower behind), and the room between them (less the ego and
  // 3 m each side) closes at their speed difference.
  obs.agents = {car(1, 160.0, -3.5, 20.0), car(2, 50.0, -3.5, 21.0)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));  // room 92 m, 1 m/s: 92 s ≥ 20 s
  gap.reset();
  gap.apply(obs, keep);
  obs.agents = {car(1, 160.0, -3.5, 20.0), car(2, 50.0, -3.5, 26.0)};
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));  // room 77 m, 6 m/s: 13 s < 20 s
  GapAcceptanceSettings unchecked;
  unchecked.lane_change.squeeze_time = 0.0;
  GapAcceptance plain(unchecked, kFront, 4.5, 1.8);
  plain.apply(obs, keep);
  EXPECT_FALSE((plain.apply(obs, change), plain.waiting_for_gap()));
}

TEST_F(LaneChange, ASqueezeCountsEveryVehicleOfTheLaneNotOnlyTheNearest) {
  // Others pass through each other here: a slower car beyond a faster leader bounds the room
  // ahead, a faster car beyond a slower follower the room behind. Each gap alone is wide enough;
  // 23 s from now (the merge and squeeze_time) the room must still hold the ego and 3 m each side.
  obs.agents = {car(1, 160.0, -3.5, 24.0), car(3, 200.0, -3.5, 17.0), car(2, 50.0, -3.5, 21.0)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));  // 588.75 − 535.25 = 53.5 m ≥ 10.5
  gap.reset();
  gap.apply(obs, keep);
  obs.agents[2] = car(2, 50.0, -3.5, 23.0);  // 588.75 − 581.25 = 7.5 m: car 3 closes it
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  gap.reset();
  gap.apply(obs, keep);
  // Behind: the nearest follower at the leader's speed, a faster one 60 m further back.
  obs.agents = {car(1, 160.0, -3.5, 20.0), car(2, 80.0, -3.5, 20.0)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  obs.agents.push_back(car(3, 20.0, -3.5, 26.0));  // at 23 s 2.5 m ahead of the leader's rear
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
}

TEST_F(LaneChange, WaitingInAClosingOwnLaneItClosesUpToTheLead) {
  // A slow car alongside in the target lane keeps it waiting behind its lead (14 m/s, 30 m ahead).
  obs.ego.v = 15.0;
  gap.apply(obs, keep);
  obs.agents = {car(1, 101.0, -3.5, 10.0), car(2, 130.0, 0.0, 14.0)};
  const TaskCommand& calm = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(calm.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_DOUBLE_EQ(calm.gap, 20.0);  // follow_gap
  // A faster follower in its own lane closes the room behind it (47 − 13.5 m at 4 m/s: 8.4 s):
  // it follows at the gap a merge asks for ahead, 3 m + 0.3 s × 15 m/s, leaving the follower
  // the rest of the room.
  obs.agents.push_back(car(3, 83.0, 0.0, 18.0));
  const TaskCommand& urgent = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  ASSERT_TRUE(gap.urgent());
  EXPECT_EQ(urgent.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_DOUBLE_EQ(urgent.gap, 7.5);
}

TEST_F(LaneChange, AClosingOwnLaneAcceptsAGapOfTheMinimumBumperGaps) {
  // Its own lane closes in 7 s (31 m of room between a 17.7 m/s follower and a 13.3 m/s lead).
  // The target lane's gap, between two cars at the ego's 16.5 m/s, leaves 7.5 m ahead: short
  // of 3 m + 0.3 s × 21 m/s (the mean speed of an urgent merge), more than min_gap.
  obs.ego.v = 16.5;
  gap.apply(obs, keep);
  obs.agents = {car(2, 125.0, 0.0, 13.3), car(3, 85.0, 0.0, 17.7), car(4, 90.0, -3.5, 16.5),
                car(5, 112.0, -3.5, 16.5)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  EXPECT_TRUE(gap.urgent());
  // With the time gaps kept in a closing lane, it waits (and is hit from behind: neither reacts).
  GapAcceptanceSettings strict;
  strict.lane_change.urgent_time_gap_scale = 1.0;
  GapAcceptance kept(strict, kFront, 4.5, 1.8);
  kept.apply(obs, keep);
  EXPECT_TRUE((kept.apply(obs, change), kept.waiting_for_gap()));
  // Without the closing lane the time gaps hold.
  gap.reset();
  gap.apply(obs, keep);
  obs.agents[1].vs = 13.3;
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  EXPECT_FALSE(gap.urgent());
}

TEST_F(LaneChange, AClosingOwnLaneJudgesTheMergeAtThePlantsAcceleration) {
  // The ego at 14 m/s behind its lane's lead (24 m centre to centre, at 14.15 m/s); a target-lane car 13 m behind (8.5 m bumper gap) at 17.66 m/s. Merging at 2 m/s²
  // (mean 17 m/s over the 3 s) it closes 2 m: 6.5 < 3 + 0.3 s × 17.66 = 8.3 needed, wait.
  obs.ego.v = 14.0;
  gap.apply(obs, keep);
  const AgentObservation lead = car(2, 124.0, 0.0, 14.15), target_follower = car(1, 87.0, -3.5, 17.66);
  obs.agents = {lead, target_follower};
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  EXPECT_FALSE(gap.urgent());
  // A follower of its own lane at 17.9 m/s 19.5 m behind: the 34.5 m of room between it and the
  // lead (less the ego) close at 3.75 m/s, in 9.2 s < 10 s. Staying is no option: at 3 m/s²
  // (mean 18.5 m/s) the target-lane gap opens to 11 m ≥ 8.3 and it goes.
  gap.reset();
  gap.apply(obs, keep);
  obs.agents = {lead, target_follower, car(3, 80.5, 0.0, 17.9)};
  EXPECT_FALSE((gap.apply(obs, change), gap.waiting_for_gap()));
  EXPECT_TRUE(gap.urgent());
  // A follower no faster than the lead, or a rule told never to hurry: it waits.
  gap.reset();
  gap.apply(obs, keep);
  obs.agents[2].vs = 14.1;
  EXPECT_TRUE((gap.apply(obs, change), gap.waiting_for_gap()));
  EXPECT_FALSE(gap.urgent());
  GapAcceptanceSettings patient;
  patient.lane_change.urgent_time = 0.0;
  GapAcceptance never(patient, kFront, 4.5, 1.8);
  obs.agents[2].vs = 17.9;
  never.apply(obs, keep);
  EXPECT_TRUE((never.apply(obs, change), never.waiting_for_gap()));
  EXPECT_FALSE(never.urgent());
}

TEST_F(LaneChange, ACarCloseBehindThatDoesNotPassIsLeftBehindOrLetPast) {
  // 2.5 m behind in the target lane at 22 m/s, no faster than the ego will go: it would stay
  // there. With no lead in its own lane the ego pulls ahead of it at its speed + drop_speed.
  obs.agents = {car(1, 93.0, -3.5, 22.0)};
  const TaskCommand& ahead = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(ahead.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_DOUBLE_EQ(ahead.v_ref, 24.0);
  // A lead at 21 m/s in its own lane keeps it from pulling ahead: it lets the car past instead,
  // cruising 2 m/s below it (following the lead would hold it beside the car).
  obs.agents.push_back(car(2, 130.0, 0.0, 21.0));
  const TaskCommand& past = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(past.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_DOUBLE_EQ(past.v_ref, 20.0);
  // Not with a faster car close behind it in its own lane: it follows its lead as before.
  obs.agents.push_back(car(3, 85.0, 0.0, 21.0));
  const TaskCommand& boxed = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(boxed.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_DOUBLE_EQ(boxed.v_ref, 22.0);
  // Behind a lead at 18 m/s the car at 22 passes by itself (4 m/s faster): nothing changes.
  obs.agents = {car(1, 93.0, -3.5, 22.0), car(2, 130.0, 0.0, 18.0)};
  const TaskCommand& by_itself = gap.apply(obs, change);
  EXPECT_EQ(by_itself.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_DOUBLE_EQ(by_itself.v_ref, 22.0);
}

TEST_F(LaneChange, BesideACarItCannotPassItDropsBehindIt) {
  // Its own lane's lead (15 m/s) keeps it from passing the car alongside (20 m/s).
  obs.agents = {car(1, 101.0, -3.5, 20.0), car(2, 130.0, 0.0, 15.0)};
  const TaskCommand& t = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_DOUBLE_EQ(t.v_ref, 18.0);  // the car's speed − drop_speed
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kAdaptiveCruise);  // the lead is slower still
  // A lead at 19 m/s, 15.5 m ahead: following it would hold the ego beside the car; it cruises
  // at 18 m/s instead (the lead pulls away), and the follow rule does not take over.
  obs.agents = {car(1, 101.0, -3.5, 20.0), car(2, 120.0, 0.0, 19.0)};
  const TaskCommand& drop = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_EQ(drop.longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_DOUBLE_EQ(drop.v_ref, 18.0);
  EXPECT_EQ(gap.following(), -1);
  // The lead braking below 18 m/s is followed again.
  obs.agents[1].vs = 16.0;
  EXPECT_EQ(gap.apply(obs, change).longitudinal, LongitudinalTask::kAdaptiveCruise);
  // No lead and 22 m/s against a car at 19 m/s: it passes it instead.
  obs.agents = {car(1, 101.0, -3.5, 19.0)};
  const TaskCommand& pass = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_DOUBLE_EQ(pass.v_ref, 22.0);
  // A faster car passing from behind is not followed down.
  obs.agents = {car(1, 90.0, -3.5, 25.0), car(2, 130.0, 0.0, 15.0)};
  const TaskCommand& behind = gap.apply(obs, change);
  ASSERT_TRUE(gap.waiting_for_gap());
  EXPECT_DOUBLE_EQ(behind.v_ref, 22.0);
}

TEST_F(LaneChange, CruisingBehindASlowerCarFollowsIt) {
  // Lane keep at 20 m/s: a car 25.5 m ahead (bumper) at 15 m/s would be within 20 m in 3 s.
  obs.agents = {car(1, 130.0, 0.0, 15.0)};
  const TaskCommand& t = gap.apply(obs, keep);
  EXPECT_EQ(gap.following(), 1);
  EXPECT_EQ(t.longitudinal, LongitudinalTask::kAdaptiveCruise);
  EXPECT_EQ(t.lead_id, 1);
  EXPECT_DOUBLE_EQ(t.gap, 20.0);
  EXPECT_DOUBLE_EQ(t.v_ref, 20.0);
  // Far ahead, or not slower: constant speed.
  gap.reset();
  obs.agents = {car(1, 200.0, 0.0, 15.0)};
  EXPECT_EQ(gap.apply(obs, keep).longitudinal, LongitudinalTask::kConstantSpeed);
  obs.agents = {car(1, 130.0, 0.0, 21.0)};
  EXPECT_EQ(gap.apply(obs, keep).longitudinal, LongitudinalTask::kConstantSpeed);
  // Already nearer than 20 m: the gap found is held (at least 10 m), not opened by braking.
  gap.reset();
  obs.agents = {car(1, 117.0, 0.0, 15.0)};
  EXPECT_DOUBLE_EQ(gap.apply(obs, keep).gap, 12.5);
  // A lead that speeds up to the set speed or past it is let go (ACC has no set speed and would
  // take the ego past 20 m/s behind it), even nearer than the gap.
  obs.agents[0].vs = 20.0;
  EXPECT_EQ(gap.apply(obs, keep).longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_EQ(gap.following(), -1);
  // Boxed in by a faster car close behind: no following.
  gap.reset();
  obs.agents = {car(1, 130.0, 0.0, 15.0), car(2, 90.0, 0.0, 22.0)};
  EXPECT_EQ(gap.apply(obs, keep).longitudinal, LongitudinalTask::kConstantSpeed);
  EXPECT_EQ(gap.following(), -1);
  // Switched off.
  GapAcceptanceSettings off;
  off.follow.enabled = false;
  GapAcceptance plain(off, kFront, 4.5, 1.8);
  obs.agents = {car(1, 130.0, 0.0, 15.0)};
  EXPECT_EQ(plain.apply(obs, keep).longitudinal, LongitudinalTask::kConstantSpeed);
}

// The ego at s = 50 on the centre line of the middle of three 3.5 m lanes at 15 m/s, an Avoid
// task for an obstacle 40 m ahead in its lane.
struct AvoidObstacle : ::testing::Test {
  Observation obs;
  TaskCommand avoid;
  GapAcceptance gap{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  static AgentObservation obstacle(int id, double s, double d) {
    AgentObservation o = car(id, s, d, 0.0);
    o.kind = AgentKind::kObstacle;
    return o;
  }
  AvoidObstacle() {
    obs.ego.s = 50.0;
    obs.ego.v = 15.0;
    obs.d_min = -5.25;
    obs.d_max = 5.25;
    obs.agents = {obstacle(1, 90.0, 0.0)};
    avoid.lateral = LateralTask::kAvoid;
    avoid.avoid_id = 1;
    avoid.v_ref = 15.0;
  }
};

TEST_F(AvoidObstacle, CentredWithBothSidesFreeItPassesOnTheLeftOrWhereItLeans) {
  const TaskCommand& t = gap.apply(obs, avoid);
  EXPECT_EQ(t.lateral, LateralTask::kAvoid);
  EXPECT_DOUBLE_EQ(t.pass_d, 3.5);
  GapAcceptance leaning{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  obs.ego.d = -0.1;
  EXPECT_DOUBLE_EQ(leaning.apply(obs, avoid).pass_d, -3.5);
}

TEST_F(AvoidObstacle, WithOneSideTakenOrOffTheRoadItGivesNoSide) {
  obs.agents.push_back(car(2, 52.0, 3.5, 15.0));  // alongside on the left
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));
  obs.agents.pop_back();
  obs.d_max = 1.75;  // no lane on the left
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));
}

TEST_F(AvoidObstacle, ASideLaneBlockedFurtherOnIsTheWorseWayRound) {
  obs.agents.push_back(obstacle(3, 150.0, 3.5));  // far enough not to block the passage itself
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, -3.5);
}

TEST_F(AvoidObstacle, ASideLaneBlockedAgainRightBeyondTheObstacleIsATrap) {
  // The right lane is free but blocked again 10 m beyond the obstacle (< 3 s × 15 m/s): no way
  // back in between. The left is shut only by a squeeze — a car 150 m ahead at 10 m/s and one
  // 25.5 m behind at 18 m/s close it within 23 s — which a lane passed through need not outlast.
  obs.agents.push_back(obstacle(3, 100.0, -3.5));
  obs.agents.push_back(car(4, 200.0, 3.5, 10.0));
  obs.agents.push_back(car(5, 20.0, 3.5, 18.0));
  GapAcceptanceSettings no_trap;
  no_trap.avoid.trap_time = 0.0;
  GapAcceptance before(no_trap, kFront, 4.5, 1.8);
  EXPECT_TRUE(std::isnan(before.apply(obs, avoid).pass_d));  // one side free: no side given
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);
  // It stays while the trap lasts, and goes when the left is taken for a pass too.
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);
  obs.agents.push_back(car(2, 52.0, 3.5, 15.0));  // alongside on the left
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));
  // Far enough beyond (60 m > 45 m) the right lane is no trap: one side free, no side given.
  obs.agents.pop_back();
  obs.agents[1].s = 150.0;
  GapAcceptance far(GapAcceptanceSettings{}, kFront, 4.5, 1.8);
  EXPECT_TRUE(std::isnan(far.apply(obs, avoid).pass_d));
}

TEST_F(AvoidObstacle, WithTheSideLaneShutBesideTheObstacleItPassesTwoLanesOver) {
  // The ego in the right lane; beside its obstacle another stands in the middle lane, and the
  // right lane's other side is off the road. The way round is the left lane, across the middle one.
  obs.ego.d = -3.5;
  avoid.d_ref = -3.5;
  obs.agents = {obstacle(1, 90.0, -3.5), obstacle(3, 89.6, 0.0)};
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5) << "the side stays";
  // A car about to pass in the left lane takes it: no side.
  obs.agents.push_back(car(2, 52.0, 3.5, 15.0));
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));
  // Nor with traffic moving in the middle lane, which the ego would cross.
  obs.agents.back().d = 0.0;
  GapAcceptance crossing{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  EXPECT_TRUE(std::isnan(crossing.apply(obs, avoid).pass_d));
  // Nor when the left lane is shut too, right beyond the obstacle.
  obs.agents.back() = obstacle(4, 100.0, 3.5);
  GapAcceptance shut{GapAcceptanceSettings{}, kFront, 4.5, 1.8};
  EXPECT_TRUE(std::isnan(shut.apply(obs, avoid).pass_d));
}

TEST_F(AvoidObstacle, ASideStaysOnceTheEgoIsOnItsWayAndGoesWhileCentredWhenTaken) {
  ASSERT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);
  obs.agents.push_back(car(2, 52.0, 3.5, 15.0));
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));  // still centred: no side
  obs.agents.pop_back();
  ASSERT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);
  obs.ego.d = 1.0;  // on its way left
  obs.agents.push_back(car(2, 52.0, 3.5, 15.0));
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, 3.5);  // the side stays
  avoid.lateral = LateralTask::kLaneKeep;
  EXPECT_TRUE(std::isnan(gap.apply(obs, avoid).pass_d));
}

TEST_F(AvoidObstacle, ASideTheTaskGivesAndASwitchedOffRuleArePassedThrough) {
  avoid.pass_d = -3.5;
  EXPECT_DOUBLE_EQ(gap.apply(obs, avoid).pass_d, -3.5);
  avoid.pass_d = std::numeric_limits<double>::quiet_NaN();
  GapAcceptance off(switched_off(), kFront, 4.5, 1.8);
  EXPECT_TRUE(std::isnan(off.apply(obs, avoid).pass_d));
  GapAcceptanceSettings no_side;
  no_side.avoid.enabled = false;
  GapAcceptance without(no_side, kFront, 4.5, 1.8);
  EXPECT_TRUE(std::isnan(without.apply(obs, avoid).pass_d));
}

TEST(GapAcceptanceSettings, OutOfRangeValuesAreNamed) {
  GapAcceptanceSettings s;
  s.zones.go_acceleration = 0.0;
  EXPECT_THROW(
      {
        try {
          GapAcceptance g(s, kFront, 4.5, 1.8);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("go_acceleration"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  s = {};
  s.zones.time_after = -1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.lane_change.merge_time = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.avoid.lane_width = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(ConflictZoneValidation, NonFiniteOrReversedFieldsAreRejected) {
  Observation obs;
  obs.conflict_zones.push_back({60.0, 70.0, {{1, 2.0, 3.0}}});
  EXPECT_NO_THROW(validate(obs));
  obs.conflict_zones[0].occupancy[0].t_to = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(obs), std::invalid_argument);
  obs.conflict_zones[0].occupancy[0].t_to = 1.0;
  EXPECT_THROW(validate(obs), std::invalid_argument);
  obs.conflict_zones[0].occupancy.clear();
  obs.conflict_zones[0].s_exit = 50.0;
  EXPECT_THROW(validate(obs), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::builder

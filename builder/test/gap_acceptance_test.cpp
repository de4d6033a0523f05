#include "builder/gap_acceptance.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "builder/aggregator.hpp"

namespace mpcb::builder {
namespace {

constexpr double kFront = 2.25;  // ego centre to front bumper

// The ego at s = 50, 5 m/s on a CS task at 5 m/s; one zone at s ∈ [60, 70]: at 5 m/s it is
// inside from t = 2 s to t = 4 s, so with the default safety times (1 s before, 1.5 s after) it
// needs the zone free over [1, 5.5] s.
struct OneZone : ::testing::Test {
  Observation obs;
  TaskCommand task;
  GapAcceptance gap{GapAcceptanceSettings{}, kFront};
  OneZone() {
    obs.ego.s = 50.0;
    obs.ego.v = 5.0;
    task.v_ref = 5.0;
    obs.conflict_zones.push_back({60.0, 70.0, {}});
  }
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

TEST_F(OneZone, AStopTaskAndADisabledRuleArePassedThrough) {
  occupy(3.0, 3.5);
  task.longitudinal = LongitudinalTask::kStop;
  task.s_stop = 100.0;
  EXPECT_DOUBLE_EQ(gap.apply(obs, task).s_stop, 100.0);
  GapAcceptanceSettings off;
  off.enabled = false;
  GapAcceptance disabled(off, kFront);
  task.longitudinal = LongitudinalTask::kConstantSpeed;
  EXPECT_EQ(disabled.apply(obs, task).longitudinal, LongitudinalTask::kConstantSpeed);
}

TEST(GapAcceptanceSettings, OutOfRangeValuesAreNamed) {
  GapAcceptanceSettings s;
  s.go_acceleration = 0.0;
  EXPECT_THROW(
      {
        try {
          GapAcceptance g(s, kFront);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("go_acceleration"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  s = {};
  s.time_after = -1.0;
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

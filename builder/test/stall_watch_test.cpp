#include <gtest/gtest.h>

#include <stdexcept>

#include "builder/stall_watch.hpp"

namespace mpcb::builder {
namespace {

TaskCommand cruise(double v_ref) {
  TaskCommand t;
  t.longitudinal = LongitudinalTask::kConstantSpeed;
  t.v_ref = v_ref;
  return t;
}

/// Cycles of `period` from `t0` while the ego moves at `v`; the times at which the watch fired.
std::vector<double> fired(StallWatch& w, double t0, double t1, double v, const TaskCommand& task) {
  std::vector<double> at;
  for (int k = 0; t0 + k * 0.01 < t1 - 1e-9; ++k) {
    const double t = t0 + k * 0.01;
    if (w.due(t, v, task)) at.push_back(t);
  }
  return at;
}

TEST(StallWatch, StandingUnderConstantSpeedDiscardsThePlanEveryPeriod) {
  StallWatch w{StallWatchSettings{}};
  const std::vector<double> at = fired(w, 0.0, 7.0, 0.0, cruise(10.0));
  ASSERT_EQ(at.size(), 3u);
  EXPECT_NEAR(at[0], 2.0, 1e-9);
  EXPECT_NEAR(at[1], 4.0, 1e-9);
  EXPECT_NEAR(at[2], 6.0, 1e-9);
}

TEST(StallWatch, MovingOrATaskThatMayStandNeverDiscards) {
  StallWatch w{StallWatchSettings{}};
  EXPECT_TRUE(fired(w, 0.0, 5.0, 0.5, cruise(10.0)).empty());  // moving
  EXPECT_TRUE(fired(w, 5.0, 10.0, 0.0, cruise(0.0)).empty());  // asked to stand
  TaskCommand stop = cruise(10.0);
  stop.longitudinal = LongitudinalTask::kStop;
  EXPECT_TRUE(fired(w, 10.0, 15.0, 0.0, stop).empty());
  TaskCommand follow = cruise(10.0);
  follow.longitudinal = LongitudinalTask::kAdaptiveCruise;
  EXPECT_TRUE(fired(w, 15.0, 20.0, 0.0, follow).empty());
  StallWatchSettings off;
  off.enabled = false;
  StallWatch w_off{off};
  EXPECT_TRUE(fired(w_off, 0.0, 5.0, 0.0, cruise(10.0)).empty());
}

TEST(StallWatch, MovingAgainRestartsTheCount) {
  StallWatch w{StallWatchSettings{}};
  EXPECT_TRUE(fired(w, 0.0, 1.5, 0.0, cruise(10.0)).empty());
  EXPECT_TRUE(fired(w, 1.5, 1.6, 1.0, cruise(10.0)).empty());  // drove off briefly
  const std::vector<double> at = fired(w, 1.6, 4.0, 0.0, cruise(10.0));
  ASSERT_EQ(at.size(), 1u);
  EXPECT_NEAR(at[0], 3.6, 1e-9);  // 2 s after it stood again, not after it first stood
  w.reset();
  EXPECT_TRUE(fired(w, 4.0, 5.9, 0.0, cruise(10.0)).empty());
}

TEST(StallWatch, BadSettingsNameTheField) {
  StallWatchSettings s;
  s.time = 0.0;
  EXPECT_THROW({ StallWatch w{s}; }, std::invalid_argument);
  s = {};
  s.speed = -1.0;
  try {
    StallWatch w{s};
    FAIL() << "negative speed accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos) << e.what();
  }
  s = {};
  s.newton_iterations = 0;
  EXPECT_THROW({ StallWatch w{s}; }, std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::builder

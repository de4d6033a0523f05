#include <gtest/gtest.h>

#include <memory>

#include "sim/agents/agents.hpp"

namespace mpcb::sim {
namespace {

std::shared_ptr<const ReferencePath> straight() {
  return std::make_shared<const ReferencePath>(std::vector<PathSegment>{{0.0, 1000.0, Vec2::Zero(), 0.0, 0.0}});
}

TEST(Agents, AVehicleBrakesHoldsAndResumesAlongItsPath) {
  // 20 m/s; from t = 2 s brake at 5 m/s² to 5 m/s (3 s), hold until t = 7 s, back to 20 m/s at
  // 1.5 m/s² (10 s).
  PathMotion m{straight(), 10.0, 0.0, 20.0, {{2.0, 5.0, 5.0}, {7.0, 1.5, 20.0}}};
  const auto at = [&](double t) { return m.travelled(t); };
  EXPECT_DOUBLE_EQ(at(1.0).first, 20.0);
  EXPECT_DOUBLE_EQ(at(2.0).second, 20.0);
  EXPECT_NEAR(at(3.0).second, 15.0, 1e-12);
  EXPECT_NEAR(at(3.0).first, 40.0 + 20.0 - 2.5, 1e-12);
  EXPECT_NEAR(at(6.0).second, 5.0, 1e-12);
  const double braked = 40.0 + 20.0 * 3.0 - 0.5 * 5.0 * 9.0;  // 77.5 m at t = 5 s
  EXPECT_NEAR(at(6.0).first, braked + 5.0, 1e-12);
  EXPECT_NEAR(at(9.0).second, 5.0 + 3.0, 1e-12);
  EXPECT_NEAR(at(17.0).second, 20.0, 1e-12);
  EXPECT_NEAR(at(20.0).first, at(17.0).first + 60.0, 1e-9);
  // The agent's state follows: position and velocity along the path.
  Agent a = make_vehicle(1, straight(), 10.0, 20.0);
  std::get<PathMotion>(a.motion).speed_changes = m.speed_changes;
  EXPECT_NEAR(a.state_at(3.0).position.x(), 10.0 + 57.5, 1e-9);
  EXPECT_NEAR(a.state_at(3.0).velocity.x(), 15.0, 1e-9);
}

TEST(Agents, BrakingToAStandstillNeverReverses) {
  const PathMotion m{straight(), 0.0, 0.0, 10.0, {{0.0, 8.0, 0.0}}};
  EXPECT_NEAR(m.travelled(1.25).first, 6.25, 1e-12);
  EXPECT_DOUBLE_EQ(m.travelled(100.0).first, m.travelled(1.25).first);
  EXPECT_DOUBLE_EQ(m.travelled(100.0).second, 0.0);
}

TEST(Agents, ALaterChangeTakesOverFromAnUnfinishedOne) {
  // Braking from 10 m/s at 2 m/s² towards 0 is interrupted at t = 1 s (8 m/s) by a change back
  // up to 10 m/s at 1 m/s².
  const PathMotion m{straight(), 0.0, 0.0, 10.0, {{0.0, 2.0, 0.0}, {1.0, 1.0, 10.0}}};
  EXPECT_NEAR(m.travelled(1.0).second, 8.0, 1e-12);
  EXPECT_NEAR(m.travelled(2.0).second, 9.0, 1e-12);
  EXPECT_NEAR(m.travelled(2.0).first, 9.0 + 8.5, 1e-12);
  EXPECT_NEAR(m.travelled(5.0).second, 10.0, 1e-12);
}

TEST(Agents, APedestrianThatTurnsBackWalksTheWayItCame) {
  WalkMotion w;
  w.start = Vec2(50.0, -3.3);
  w.direction = Vec2(0.0, 1.0);
  w.speed = 1.0;
  w.start_time = 2.0;
  w.stop_after = 2.0;
  w.stop_duration = 1.5;
  w.turn_back = true;
  const Agent p = make_pedestrian(3, w);
  EXPECT_NEAR(p.state_at(3.0).position.y(), -2.3, 1e-12);  // walking out
  EXPECT_NEAR(p.state_at(4.5).position.y(), -1.3, 1e-12);  // standing
  EXPECT_EQ(p.state_at(4.5).velocity, Vec2::Zero());
  EXPECT_NEAR(p.state_at(6.5).position.y(), -2.3, 1e-12);  // walking back
  EXPECT_NEAR(p.state_at(6.5).velocity.y(), -1.0, 1e-12);
  EXPECT_NEAR(p.state_at(6.5).yaw, -M_PI / 2, 1e-12);
  EXPECT_NEAR(p.state_at(10.0).position.y(), -5.8, 1e-12);  // past its kerb and on
}

}  // namespace
}  // namespace mpcb::sim

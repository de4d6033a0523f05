// Failed drives explained from their logs: who hit whom, how, and what the controller was doing.
#include <gtest/gtest.h>

#include "sim/drive/failure_explanation.hpp"

namespace mpcb::sim {
namespace {

/// A drive of `cycles` cycles along +x: the ego at (x_ego, 0) at speed v_ego, one agent.
DriveResult drive(AgentKind kind, double ego_v, Vec2 agent_at, Vec2 agent_velocity, int cycles = 200) {
  DriveResult r;
  r.log.agents = {{3, kind, kind == AgentKind::kPedestrian ? 0.6 : 4.5, kind == AgentKind::kPedestrian ? 0.6 : 1.8}};
  for (int k = 0; k < cycles; ++k) {
    CycleRecord c;
    c.time = 0.01 * k;
    c.ego.v = ego_v;
    c.agents = {AgentState{agent_at, 0.0, agent_velocity}};
    r.log.cycles.push_back(c);
  }
  return r;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FailureExplanation, RearEndWhileStandingOnTheFallback) {
  DriveResult r = drive(AgentKind::kVehicle, 0.0, Vec2(-4.0, 0.2), Vec2(6.0, 0.0));
  r.reason = "collision:vehicle/3";
  r.agent_id = 3;
  for (std::size_t k = 150; k < r.log.cycles.size(); ++k) r.log.cycles[k].status = ControlStatus::kFallback;
  const std::string e = explain_failure(r);
  EXPECT_TRUE(has(e, "hit from behind by vehicle/3 while standing (it at 6.0 m/s)")) << e;
  EXPECT_TRUE(has(e, "untrusted (minimal-risk fallback) in 50 of the last 100 cycles")) << e;
}

TEST(FailureExplanation, RunningIntoTheLeadAndAPedestrianCrossing) {
  DriveResult r = drive(AgentKind::kVehicle, 12.0, Vec2(4.6, 0.0), Vec2(3.0, 0.0));
  r.reason = "collision:vehicle/3";
  r.agent_id = 3;
  r.log.cycles.back().task.lateral = builder::LateralTask::kLaneChange;
  EXPECT_TRUE(has(explain_failure(r), "ran into vehicle/3 ahead at 12.0 m/s (it at 3.0 m/s), during a lane change"))
      << explain_failure(r);
  // Standing, the ego runs into nothing: a car coming at it from ahead drove into it.
  r.log.cycles.back().ego.v = 0.2;
  r.log.cycles.back().agents[0] = AgentState{Vec2(4.6, 1.0), 0.0, Vec2(-4.0, -5.0)};
  EXPECT_TRUE(has(explain_failure(r), "vehicle/3 drove into the standing ego's front (it at 6.4 m/s)")) << explain_failure(r);
  // A pedestrian on the right walking left, into the ego's path.
  r = drive(AgentKind::kPedestrian, 5.0, Vec2(2.5, -1.0), Vec2(0.0, 1.4));
  r.reason = "collision:pedestrian/3";
  r.agent_id = 3;
  EXPECT_TRUE(has(explain_failure(r), "hit pedestrian/3 crossing towards the ego's path at 5.0 m/s")) << explain_failure(r);
  r.log.cycles.back().ego.v = 0.1;
  EXPECT_TRUE(has(explain_failure(r), "pedestrian/3 walked into the standing ego, crossing from its right")) << explain_failure(r);
  // One walking along the road into the standing ego's front.
  r.log.cycles.back().agents[0] = AgentState{Vec2(2.6, 0.5), 0.0, Vec2(-1.2, 0.1)};
  EXPECT_TRUE(has(explain_failure(r), "pedestrian/3 walked into the standing ego's front, walking along its line"))
      << explain_failure(r);
}

TEST(FailureExplanation, TimeoutOffRoadAndSuccess) {
  DriveResult r = drive(AgentKind::kVehicle, 0.0, Vec2(50.0, 0.0), Vec2(0.0, 0.0), 300);
  r.reason = "timeout";
  r.log.cycles.back().residual = 2.5e4;
  EXPECT_TRUE(has(explain_failure(r), "stood still for the last 3.0 s, residual up to 2.5e+04")) << explain_failure(r);
  r.reason = "off_road";
  r.log.cycles.back().ego.v = 8.25;
  EXPECT_TRUE(has(explain_failure(r), "left the road at 8.2 m/s")) << explain_failure(r);
  r.success = true;
  r.reason.clear();
  EXPECT_EQ(explain_failure(r), "");
}

TEST(FailureExplanation, ATimeoutSaysHowFarTheLaneChangeHadCome) {
  DriveResult r = drive(AgentKind::kVehicle, 8.0, Vec2(50.0, 3.5), Vec2(8.0, 0.0), 3000);
  r.reason = "timeout";
  r.log.ego_path = {Vec2(0.0, 0.0), Vec2(100.0, 0.0), Vec2(400.0, 0.0)};
  for (CycleRecord& c : r.log.cycles) {
    c.task.lateral = builder::LateralTask::kLaneChange;
    c.task.d_ref = 3.5;
    c.ego.x = 8.0 * c.time;
  }
  EXPECT_TRUE(has(explain_failure(r), "never left its lane for the target lane (waited 30.0 s for a gap)"))
      << explain_failure(r);
  // Out of its lane from 10 s to 20 s, then back.
  for (CycleRecord& c : r.log.cycles) c.ego.y = c.time >= 10.0 && c.time < 20.0 ? 1.5 : 0.1;
  EXPECT_TRUE(has(explain_failure(r), "back in its own lane since 20.0 s")) << explain_failure(r);
  for (CycleRecord& c : r.log.cycles) c.ego.y = c.time >= 25.0 ? 2.0 : 0.1;
  EXPECT_TRUE(has(explain_failure(r), "the lane change part-way: 1.9 m of 3.4 m across, out of its lane since 25.0 s"))
      << explain_failure(r);
  // Across from 10 s, in the target lane from 12 s to 25 s, then pushed back part-way: a merge
  // that did not hold, not a change that never came across.
  for (CycleRecord& c : r.log.cycles) c.ego.y = c.time < 10.0 ? 0.1 : c.time < 12.0 ? 1.5 : c.time < 25.0 ? 3.4 : 2.0;
  EXPECT_TRUE(has(explain_failure(r), "merged into the target lane at 12.0 s and left it again at 25.0 s (1.5 m from its centre at the end)"))
      << explain_failure(r);
  EXPECT_FALSE(has(explain_failure(r), "boxed in")) << "one vehicle, level with nobody";
  // Boxed in there when it left: a slower car ahead and a faster one behind in the target lane.
  r.log.agents.push_back({7, AgentKind::kVehicle, 4.5, 1.8});
  for (CycleRecord& c : r.log.cycles) {
    c.agents = {AgentState{Vec2(c.ego.x + 10.0, 3.5), 0.0, Vec2(6.0, 0.0)},
                AgentState{Vec2(c.ego.x - 12.0, 3.6), 0.0, Vec2(9.5, 0.0)}};
  }
  EXPECT_TRUE(has(explain_failure(r), "boxed in there between vehicle/3 ahead (6.0 m/s) and vehicle/7 behind (9.5 m/s)"))
      << explain_failure(r);
  r.log.cycles[2499].agents[1].velocity = Vec2(5.0, 0.0);  // the one behind no faster: not boxed in
  EXPECT_FALSE(has(explain_failure(r), "boxed in")) << explain_failure(r);
  r.log.cycles.back().ego.y = 3.3;
  EXPECT_TRUE(has(explain_failure(r), "in the target lane (0.2 m from its centre)")) << explain_failure(r);
  // Not a lane change in the last cycle: nothing about how far one had come.
  r.log.cycles.back().task.lateral = builder::LateralTask::kLaneKeep;
  EXPECT_FALSE(has(explain_failure(r), "target lane")) << explain_failure(r);
}

}  // namespace
}  // namespace mpcb::sim

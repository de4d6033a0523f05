#include <gtest/gtest.h>

#include <cmath>

#include "builder/aggregator.hpp"
#include "builder/driving/driving_library.hpp"

namespace mpcb::builder {
namespace {

AgentObservation vehicle(int id, double s, double d, double heading = 0.0) {
  AgentObservation a;
  a.id = id;
  a.kind = AgentKind::kVehicle;
  a.s = s;
  a.d = d;
  a.vs = 10.0 * std::cos(heading);
  a.vd = 10.0 * std::sin(heading);
  a.heading = heading;
  return a;
}

AgentObservation pedestrian(int id, double s, double d) {
  AgentObservation a = vehicle(id, s, d);
  a.kind = AgentKind::kPedestrian;
  a.length = a.width = 0.6;
  return a;
}

Observation at_speed(double v) {
  Observation o;
  o.ego.v = v;
  return o;
}

/// The Aggregator with the driving library's types and rules.
struct DrivingAggregator {
  explicit DrivingAggregator(const AggregatorSettings& settings = {}) {
    driving::register_types(pool, primitives::Config{});
    driving::register_rules(aggregator, settings);
  }
  void select(const Observation& o, const TaskCommand& t, PrimitiveSet& set) { aggregator.select(o, t, set); }
  void reset() { aggregator.reset(); }
  PrimitivePool pool;
  Aggregator aggregator{pool};
};

/// (block, track id) of the requests that stand for an agent, in set order.
std::vector<std::pair<std::string, int>> agent_blocks(const PrimitiveSet& set) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& r : set.requests) {
    if (r.agent >= 0) out.emplace_back(r.block, r.track_id);
  }
  return out;
}

std::vector<std::string> types(const PrimitiveSet& set) {
  std::vector<std::string> t;
  for (const auto& r : set.requests) t.push_back(r.instance_name());
  return t;
}

TEST(Aggregator, SpeedPicksTheEgoModelWithHysteresis) {
  DrivingAggregator agg(AggregatorSettings{.kbm_max_speed = 5.0, .hysteresis = 0.25});
  PrimitiveSet set;
  const TaskCommand task;
  const auto model = [&](double v) {
    agg.select(at_speed(v), task, set);
    return set.requests.front().type;
  };
  EXPECT_EQ(model(3.0), "KBM");
  EXPECT_EQ(model(5.0), "KBM");
  EXPECT_EQ(model(5.2), "KBM");  // inside the band: stays
  EXPECT_EQ(model(5.3), "DBM");
  EXPECT_EQ(model(4.9), "DBM");  // inside the band: stays
  EXPECT_EQ(model(4.7), "KBM");

  DrivingAggregator sharp(AggregatorSettings{.kbm_max_speed = 5.0, .hysteresis = 0.0});
  sharp.select(at_speed(5.0), task, set);
  EXPECT_EQ(set.requests.front().type, "KBM");  // paper: KBM at ≤ 5.0 m/s
  sharp.select(at_speed(5.01), task, set);
  EXPECT_EQ(set.requests.front().type, "DBM");
}

TEST(Aggregator, LaneChangeKeepsToTheVehicleAheadOnceMergedUntilTheTaskChanges) {
  DrivingAggregator agg(AggregatorSettings{.lc_merged_offset = 0.5});
  PrimitiveSet set;
  Observation o = at_speed(15.0);
  o.agents = {vehicle(4, -8.0, 3.5), vehicle(5, -20.0, 7.0),  // behind, in lanes 1 and 2
              vehicle(6, 30.0, 3.5)};                           // ahead in lane 1
  TaskCommand t;
  t.lateral = LateralTask::kLaneChange;
  t.d_ref = 3.5;
  const auto lc_reads = [&](double ego_d) {
    o.ego.d = ego_d;
    agg.select(o, t, set);
    return set.requests[1].reads_block;
  };
  EXPECT_EQ(lc_reads(0.0), "pv/0");
  EXPECT_EQ(lc_reads(2.9), "pv/0");  // 0.6 m from the target centre: still merging
  EXPECT_EQ(lc_reads(3.1), "pv/2");  // merged: the vehicle ahead, not the nearer one behind
  EXPECT_EQ(lc_reads(2.5), "pv/2");  // latched while the task stays
  t.d_ref = 7.0;                     // a new lane change: a new merge
  EXPECT_EQ(lc_reads(3.5), "pv/1");
  t.lateral = LateralTask::kLaneKeep;
  agg.select(o, t, set);
  t.lateral = LateralTask::kLaneChange;
  t.d_ref = 3.5;
  EXPECT_EQ(lc_reads(3.4), "pv/2");  // merges at once: within 0.5 m
  agg.reset();
  EXPECT_EQ(lc_reads(0.0), "pv/0");
}

TEST(Aggregator, TaskCommandPicksLateralAndLongitudinal) {
  DrivingAggregator agg;
  PrimitiveSet set;
  Observation o = at_speed(10.0);
  o.agents = {vehicle(7, 30.0, 0.0), vehicle(3, 10.0, 3.5)};
  o.agents.push_back(o.agents[0]);
  o.agents.back().id = 9;
  o.agents.back().kind = AgentKind::kObstacle;
  o.agents.back().s = 45.0;

  TaskCommand t;
  agg.select(o, t, set);
  EXPECT_EQ(types(set), (std::vector<std::string>{"DBM", "LK", "CS", "PV(0)", "PV(1)", "PV(2)"}));

  t.longitudinal = LongitudinalTask::kAdaptiveCruise;
  t.lead_id = 7;
  agg.select(o, t, set);
  EXPECT_EQ(types(set)[2], "ACC");  // the lead takes the first slot
  EXPECT_EQ(set.requests[2].reads_block, "pv/0");
  EXPECT_EQ(set.find_track(7)->block, "pv/0");

  t.lateral = LateralTask::kLaneChange;
  t.d_ref = 3.5;
  t.longitudinal = LongitudinalTask::kConstantSpeed;
  agg.select(o, t, set);
  EXPECT_EQ(types(set)[1], "LC");  // vehicle 3 (nearest) is in the target lane
  EXPECT_EQ(set.requests[1].reads_block, "pv/0");
  EXPECT_EQ(set.signature(), "DBM LC>pv/0 CS PV(0) PV(1) PV(2)");
  EXPECT_EQ(set.find_track(3)->block, "pv/0");

  t.lateral = LateralTask::kAvoid;
  t.avoid_id = 9;
  t.longitudinal = LongitudinalTask::kStop;
  agg.select(o, t, set);
  EXPECT_EQ(types(set), (std::vector<std::string>{"DBM", "Avoid", "Stop", "PV(0)", "PV(1)"}));
  EXPECT_EQ(set.find_track(9), nullptr);  // the avoided obstacle is Avoid's
}

TEST(Aggregator, SafetyPrimitivesNearestFirstWithCaps) {
  DrivingAggregator agg(AggregatorSettings{.consider_distance = 50.0, .max_parallel = 2, .max_crossing = 1,
                                    .max_pedestrians = 2});
  Observation o = at_speed(8.0);
  o.agents = {vehicle(1, 40.0, 0.0),  vehicle(2, 10.0, 0.0),        vehicle(3, 20.0, 3.5),
              vehicle(4, 60.0, 0.0),  // beyond the distance
              vehicle(5, 15.0, 5.0, M_PI / 2), vehicle(6, 12.0, -5.0, -M_PI / 2),
              pedestrian(7, 30.0, 2.0), pedestrian(8, 5.0, 2.0), pedestrian(9, 20.0, 2.0)};
  PrimitiveSet set;
  agg.select(o, TaskCommand{}, set);
  const std::vector<std::pair<std::string, int>> expected{
      {"pv/0", 2}, {"pv/1", 3}, {"cv/0", 6}, {"ped/0", 8}, {"ped/1", 9}};
  EXPECT_EQ(agent_blocks(set), expected);  // slots are filled nearest first
  // The set lists safety primitives in canonical order, whatever the distances.
  EXPECT_EQ(set.signature(), "DBM LK CS PV(0) PV(1) CV(0) PED(0) PED(1)");
  EXPECT_EQ(set.summary(), "{DBM, LK, CS, PV×2, CV, PED×2}");

  // An oncoming vehicle is not parallel traffic: it crosses the ego's path (TI's southbound cars).
  o.agents = {vehicle(1, 20.0, 3.5, M_PI), vehicle(2, 10.0, 0.0, 0.1)};
  agg.select(o, TaskCommand{}, set);
  EXPECT_EQ(set.signature(), "DBM LK CS PV(0) CV(0)");
}

TEST(Aggregator, TaskNamingAnUnobservedAgentIsAnError) {
  DrivingAggregator agg;
  PrimitiveSet set;
  TaskCommand t;
  t.longitudinal = LongitudinalTask::kAdaptiveCruise;
  t.lead_id = 42;
  try {
    agg.select(at_speed(10.0), t, set);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lead vehicle 42, which is not observed"), std::string::npos)
        << e.what();
  }
  t = TaskCommand{};
  t.lateral = LateralTask::kAvoid;
  t.avoid_id = 5;
  EXPECT_THROW(agg.select(at_speed(10.0), t, set), std::invalid_argument);
  t = TaskCommand{};
  t.v_ref = std::nan("");
  EXPECT_THROW(agg.select(at_speed(10.0), t, set), std::invalid_argument);
}

TEST(Observation, NonFiniteValuesAreNamed) {
  Observation o;
  o.agents = {vehicle(1, 10.0, 0.0)};
  EXPECT_NO_THROW(validate(o));
  o.agents[0].vd = std::numeric_limits<double>::infinity();
  try {
    validate(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("agents[0] (id 1).vd"), std::string::npos) << e.what();
  }
  o.agents[0].vd = 0.0;
  o.ego.v = std::nan("");
  EXPECT_THROW(validate(o), std::invalid_argument);
  o.ego.v = 1.0;
  for (const double mu : {std::nan(""), -0.1}) {
    o.road_friction = mu;
    try {
      validate(o);
      FAIL() << "no error for road_friction " << mu;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("road_friction"), std::string::npos) << e.what();
    }
  }
  o.road_friction = 0.0;
  o.agents.push_back(o.agents[0]);
  EXPECT_THROW(validate(o), std::invalid_argument);  // id twice
  o.agents.pop_back();
  RoadZone z;
  z.kind = "speed_limit";
  z.id = 4;
  z.s_begin = 10.0;
  z.s_end = 20.0;
  o.zones = {z};
  EXPECT_NO_THROW(validate(o));
  o.zones[0].value = std::nan("");
  try {
    validate(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zones[0] (id 4).value"), std::string::npos) << e.what();
  }
  o.zones[0].value = 1.0;
  o.zones[0].s_end = 5.0;
  EXPECT_THROW(validate(o), std::invalid_argument);  // ends before it begins
}

TEST(AggregatorSettings, EveryBadFieldIsNamed) {
  const std::pair<AggregatorSettings, std::string> cases[] = {
      {{.kbm_max_speed = -1.0}, "kbm_max_speed"},
      {{.hysteresis = 6.0}, "hysteresis"},
      {{.consider_distance = 0.0}, "consider_distance"},
      {{.max_parallel = -1}, "max_parallel"},
      {{.max_crossing = -1}, "max_crossing"},
      {{.max_pedestrians = -1}, "max_pedestrians"},
      {{.crossing_heading = 2.0}, "crossing_heading"},
      {{.lc_merged_offset = std::nan("")}, "lc_merged_offset"},
  };
  for (const auto& [settings, field] : cases) {
    try {
      DrivingAggregator a(settings);
      ADD_FAILURE() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(DrivingAggregator{AggregatorSettings{}});
}

}  // namespace
}  // namespace mpcb::builder

#include <gtest/gtest.h>

#include "sim/scenario/random.hpp"
#include "sim/scenario/spawner.hpp"

namespace mpcb::sim {
namespace {

const ScenarioKind kAll[] = {ScenarioKind::kAL, ScenarioKind::kOA, ScenarioKind::kTI, ScenarioKind::kSD};

int count(const World& w, AgentKind kind) {
  int n = 0;
  for (const Agent& a : w.agents) n += a.kind == kind;
  return n;
}

TEST(Random, MappingsStayInTheirRanges) {
  Random r(7);
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const double u = r.unit();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const int k = r.integer(2, 5);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 5);
    ++seen[k - 2];
  }
  for (int s : seen) EXPECT_GT(s, 800);
}

TEST(Random, EngineIsTheStandardMt19937_64) {
  // The standard fixes the 10000th output of a default-seeded mt19937_64; our unit() is its top
  // 53 bits, so drives are the same on every conforming standard library.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
  Random r(5489u);  // the default seed
  std::mt19937_64 f(5489u);
  EXPECT_EQ(r.unit(), static_cast<double>(f() >> 11) * 0x1.0p-53);
}

TEST(Spawner, SameSeedSameWorldBitForBit) {
  for (ScenarioKind kind : kAll) {
    const Scenario sc = default_scenario(kind);
    const World a = spawn(sc, 1234), b = spawn(sc, 1234), c = spawn(sc, 1235);
    ASSERT_EQ(a.agents.size(), b.agents.size());
    bool differs = a.agents.size() != c.agents.size();
    for (std::size_t i = 0; i < a.agents.size(); ++i) {
      for (double t : {0.0, 3.7, 11.0}) {
        const AgentState x = a.agents[i].state_at(t), y = b.agents[i].state_at(t);
        EXPECT_EQ(x.position.x(), y.position.x());
        EXPECT_EQ(x.position.y(), y.position.y());
        EXPECT_EQ(x.velocity.x(), y.velocity.x());
      }
      if (i < c.agents.size() &&
          a.agents[i].state_at(0).position != c.agents[i].state_at(0).position) {
        differs = true;
      }
    }
    EXPECT_TRUE(differs) << to_string(kind);
  }
}

TEST(Spawner, ErraticAgentsChangeOnlyTheirOwnMotion) {
  // Every moving vehicle brakes, every plain walker turns back; where and how fast each agent
  // starts is the world without erratic agents, bit for bit (a stream of their own).
  for (ScenarioKind kind : kAll) {
    Scenario sc = default_scenario(kind);
    const World plain = spawn(sc, 77);
    sc.erratic.braking_probability = 1.0;
    sc.erratic.turn_back_probability = 1.0;
    const World erratic = spawn(sc, 77);
    ASSERT_EQ(plain.agents.size(), erratic.agents.size());
    for (std::size_t i = 0; i < plain.agents.size(); ++i) {
      const Agent &a = plain.agents[i], &b = erratic.agents[i];
      EXPECT_EQ(a.state_at(0.0).position, b.state_at(0.0).position) << a.name();
      EXPECT_EQ(a.state_at(0.0).velocity, b.state_at(0.0).velocity) << a.name();
      if (const auto* m = std::get_if<PathMotion>(&b.motion); m && m->speed > 0.0) {
        ASSERT_EQ(m->speed_changes.size(), 2u) << a.name();
        const SpeedChange &brake = m->speed_changes[0], &resume = m->speed_changes[1];
        EXPECT_GE(brake.start, sc.erratic.braking_time.min);
        EXPECT_LE(brake.start, sc.erratic.braking_time.max);
        EXPECT_LE(brake.target, std::min(m->speed, sc.erratic.braking_to_speed.max));
        EXPECT_DOUBLE_EQ(resume.target, m->speed);
        // At the end of the hold it is at the braked speed; long after, back at its own.
        EXPECT_NEAR(m->travelled(resume.start).second, brake.target, 1e-9);
        EXPECT_NEAR(m->travelled(resume.start + 60.0).second, m->speed, 1e-9);
      }
      if (const auto* w = std::get_if<WalkMotion>(&b.motion)) {
        const auto* before = std::get_if<WalkMotion>(&a.motion);
        EXPECT_TRUE(w->turn_back || before->stop_after >= 0.0) << a.name();
      }
    }
  }
}

TEST(Spawner, SanityRulesHoldOverManySeeds) {
  for (ScenarioKind kind : kAll) {
    const Scenario sc = default_scenario(kind);
    auto road = std::make_shared<const ScenarioRoad>(build_road(sc));
    for (std::uint64_t seed = 0; seed < 150; ++seed) {
      const World w = spawn(sc, seed, road);
      const OrientedBox ego = w.ego_footprint();
      for (std::size_t i = 0; i < w.agents.size(); ++i) {
        const Agent& a = w.agents[i];
        ASSERT_FALSE(overlaps(ego, a.footprint_at(0.0))) << to_string(kind) << " seed " << seed;
        for (std::size_t j = i + 1; j < w.agents.size(); ++j) {
          ASSERT_FALSE(overlaps(a.footprint_at(0.0), w.agents[j].footprint_at(0.0)));
          const auto* ma = std::get_if<PathMotion>(&a.motion);
          const auto* mb = std::get_if<PathMotion>(&w.agents[j].motion);
          if (ma && mb && ma->path == mb->path) {
            ASSERT_GE(std::abs(ma->s0 - mb->s0) - 4.5, 10.0 - 1e-9);
          }
        }
      }
      ASSERT_TRUE(w.road->drivable.contains(ego));
    }
  }
}

TEST(Spawner, AlFollowsTheScenario) {
  const Scenario sc = default_scenario(ScenarioKind::kAL);
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const World w = spawn(sc, seed);
    EXPECT_EQ(w.ego.x, 100.0);
    EXPECT_EQ(w.ego.y, 1.75);
    EXPECT_EQ(w.ego.v, 18.0);
    const Agent& lead = w.agents.front();
    const auto& m = std::get<PathMotion>(lead.motion);
    const double gap = m.s0 - 2.25 - (100.0 + 2.25);
    EXPECT_GE(gap, 25.0);
    EXPECT_LE(gap, 40.0);
    EXPECT_GE(m.speed, 13.0);
    EXPECT_LE(m.speed, 16.0);
    int target = 0, behind = 0;
    for (const Agent& a : w.agents) {
      const auto& ma = std::get<PathMotion>(a.motion);
      if (a.lane == 1) {
        ++target;
        EXPECT_GE(ma.s0 - 2.25 - 97.75, -60.0 - 1e-9);
        EXPECT_LE(ma.s0 - 2.25 - 97.75, 120.0 + 1e-9);
        EXPECT_GE(ma.speed, 16.0);
        EXPECT_LE(ma.speed, 23.0);
      } else if (ma.s0 < 100.0) {
        ++behind;
        EXPECT_GE(97.75 - (ma.s0 + 2.25), 20.0 - 1e-9);
      }
    }
    EXPECT_GE(target, 2);
    EXPECT_LE(target, 5);
    EXPECT_LE(behind, 2);
  }
}

TEST(Spawner, OaTiSdFollowTheScenario) {
  const Scenario oa = default_scenario(ScenarioKind::kOA);
  const Scenario ti = default_scenario(ScenarioKind::kTI);
  const Scenario sd = default_scenario(ScenarioKind::kSD);
  int extra = 0, stops = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const World o = spawn(oa, seed);
    const int n_obst = count(o, AgentKind::kObstacle);
    int in_middle = 0;
    for (const Agent& a : o.agents) {
      if (a.kind == AgentKind::kObstacle) in_middle += std::abs(a.state_at(0).position.y()) <= 0.5;
      if (a.kind == AgentKind::kVehicle) {
        EXPECT_NE(a.lane, 1);
      }
    }
    EXPECT_GE(in_middle, 1);
    EXPECT_LE(in_middle, 3);
    extra += n_obst - in_middle;
    EXPECT_GE(count(o, AgentKind::kVehicle), 2);
    EXPECT_LE(count(o, AgentKind::kVehicle), 6);

    const World t = spawn(ti, seed);
    std::vector<double> arrivals;
    for (const Agent& a : t.agents) {
      if (a.kind == AgentKind::kVehicle) {
        const auto& m = std::get<PathMotion>(a.motion);
        arrivals.push_back((80.0 - (m.s0 + 2.25)) / m.speed);  // front bumper to the box
      } else {
        const auto& m = std::get<WalkMotion>(a.motion);
        EXPECT_NEAR(std::abs(m.start.y()), 3.8, 1e-12);
        EXPECT_GE(m.start.x(), 5.0);
        EXPECT_LE(m.start.x(), 8.0);
        if (m.stop_after >= 0) {
          ++stops;
          EXPECT_GE(m.stop_duration, 3.0);
          EXPECT_LE(m.stop_duration, 8.0);
        }
      }
    }
    for (std::size_t i = 0; i < arrivals.size(); ++i) {
      EXPECT_GE(arrivals[i], 1.0 - 1e-9);
      EXPECT_LE(arrivals[i], 12.0 + 1e-9);
      for (std::size_t j = i + 1; j < arrivals.size(); ++j) {
        EXPECT_GE(std::abs(arrivals[i] - arrivals[j]), 2.5 - 1e-9);
      }
    }
    const World s = spawn(sd, seed);
    EXPECT_GE(count(s, AgentKind::kPedestrian), 2);
    EXPECT_LE(count(s, AgentKind::kPedestrian), 6);
  }
  // Probabilities 0.3 and 0.2 · P(at least one pedestrian) = 0.16 over 200 drives.
  EXPECT_GT(extra, 35);
  EXPECT_LT(extra, 90);
  EXPECT_GT(stops, 15);
  EXPECT_LT(stops, 55);
}

TEST(Spawner, ImpossibleSpawnFailsWithAClearError) {
  Scenario sc = default_scenario(ScenarioKind::kAL);
  auto& al = std::get<AlSettings>(sc.settings);
  al.target_count = {5, 5};
  al.target_rear_offset = {0.0, 20.0};
  sc.spawn.max_attempts = 50;
  try {
    spawn(sc, 3);
    FAIL() << "expected SpawnError";
  } catch (const SpawnError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scenario AL, seed 3: could not place target-lane vehicle"), std::string::npos) << m;
    EXPECT_NE(m.find("after 50 attempts"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace mpcb::sim

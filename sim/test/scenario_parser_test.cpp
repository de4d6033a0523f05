#include <gtest/gtest.h>

#include "sim/scenario/scenario_parser.hpp"

namespace mpcb::sim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "<no error>";
}

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_TRUE(a.simulation == b.simulation);
  EXPECT_TRUE(a.ego_vehicle == b.ego_vehicle);
  EXPECT_TRUE(a.agents == b.agents);
  EXPECT_TRUE(a.spawn == b.spawn);
  EXPECT_TRUE(a.erratic == b.erratic);
  EXPECT_TRUE(a.settings == b.settings);
}

TEST(ScenarioParser, ShippedFilesHoldExactlyTheDefaults) {
  for (ScenarioKind kind : {ScenarioKind::kAL, ScenarioKind::kOA, ScenarioKind::kTI, ScenarioKind::kSD}) {
    SCOPED_TRACE(to_string(kind));
    const Scenario s = load_scenario(std::string(MPCB_SCENARIO_DIR) + "/" + to_string(kind) + ".yaml");
    expect_same(s, default_scenario(kind));
  }
}

TEST(ScenarioParser, TheStressSetIsHarderThanTheDefaults) {
  for (ScenarioKind kind : {ScenarioKind::kAL, ScenarioKind::kOA, ScenarioKind::kTI, ScenarioKind::kSD}) {
    SCOPED_TRACE(to_string(kind));
    const Scenario s = load_scenario(std::string(MPCB_SCENARIO_DIR) + "/stress/" + to_string(kind) + ".yaml");
    const Scenario d = default_scenario(kind);
    EXPECT_EQ(s.kind, kind);
    EXPECT_EQ(s.name, std::string(to_string(kind)) + "_stress");
    EXPECT_LT(s.ego_vehicle.mu, d.ego_vehicle.mu);
    EXPECT_GT(s.erratic.braking_probability + s.erratic.turn_back_probability, 0.0);
    // Agents brake no harder than the road allows them.
    EXPECT_LE(s.erratic.braking_deceleration.max, s.ego_vehicle.mu * 9.81);
  }
}

TEST(ScenarioParser, TheDenseALVariantDiffersOnlyInItsTargetLaneTraffic) {
  Scenario s = load_scenario(std::string(MPCB_SCENARIO_DIR) + "/variants/AL_dense.yaml");
  EXPECT_EQ(s.name, "AL_dense");
  EXPECT_EQ(s.al().target_count.min, 4);
  EXPECT_EQ(s.al().target_count.max, 7);
  // Otherwise AL as shipped.
  s.name = "AL";
  std::get<AlSettings>(s.settings).target_count = AlSettings{}.target_count;
  expect_same(s, default_scenario(ScenarioKind::kAL));
}

TEST(ScenarioParser, ErraticValuesAreRead) {
  const Scenario s = parse_scenario(
      "scenario: SD\nerratic:\n  turn_back_probability: 0.25\n  braking_hold: [2.0, 3.0]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(s.erratic.turn_back_probability, 0.25);
  EXPECT_DOUBLE_EQ(s.erratic.braking_hold.max, 3.0);
  EXPECT_NE(error_of("scenario: SD\nerratic:\n  braking_probability: 2\n")
                .find("t.yaml:3:24: erratic.braking_probability: value 2 is out of range [0, 1]"),
            std::string::npos)
      << error_of("scenario: SD\nerratic:\n  braking_probability: 2\n");
  EXPECT_NE(error_of("scenario: SD\nerratic:\n  braking_deceleration: [0, 5]\n").find("erratic.braking_deceleration"),
            std::string::npos);
}

TEST(ScenarioParser, MinimalFileGivesTheDefaultsAndKeysOverrideThem) {
  expect_same(parse_scenario("scenario: TI\n"), default_scenario(ScenarioKind::kTI));
  const Scenario s = parse_scenario("scenario: AL\nname: AL-fast\nlead:\n  speed: [20, 21]\n");
  EXPECT_EQ(s.name, "AL-fast");
  EXPECT_EQ(s.al().lead_speed, (Range{20.0, 21.0}));
  EXPECT_EQ(s.al().lead_gap, (Range{25.0, 40.0}));
}

TEST(ScenarioParser, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of("scenario: AL\nroad:\n  lanes: 2\n  lane_widht: 3.5\n");
  EXPECT_NE(e.find("t.yaml:4:3: road.lane_widht: unknown key"), std::string::npos) << e;
  const std::string top = error_of("scenario: SD\nroads: {}\n");
  EXPECT_NE(top.find("t.yaml:2:1: roads: unknown key"), std::string::npos) << top;
}

TEST(ScenarioParser, ZonesAreReadAndTheirErrorsNamed) {
  const Scenario s = parse_scenario(
      "scenario: SD\nzones:\n  - kind: speed_limit\n    s_begin: 40\n    s_end: 90\n    value: 2.5\n"
      "  - kind: road_works\n    id: 7\n    s_begin: 100\n    s_end: 110\n    d_left: 1.0\n");
  ASSERT_EQ(s.zones.size(), 2u);
  EXPECT_EQ(s.zones[0].kind, "speed_limit");
  EXPECT_EQ(s.zones[0].id, 0);
  EXPECT_EQ(s.zones[0].value, 2.5);
  EXPECT_EQ(s.zones[1].id, 7);
  EXPECT_EQ(s.zones[1].d_left, 1.0);
  EXPECT_TRUE(parse_scenario("scenario: SD\n").zones.empty());
  const std::string backwards = error_of("scenario: SD\nzones:\n  - kind: x\n    s_begin: 9\n    s_end: 3\n");
  EXPECT_NE(backwards.find("t.yaml:5:12: zones[0].s_end: must not be less than s_begin"), std::string::npos) << backwards;
  const std::string unknown = error_of("scenario: SD\nzones:\n  - kind: x\n    s_begin: 1\n    s_end: 3\n    speed: 2\n");
  EXPECT_NE(unknown.find("t.yaml:6:5: zones[0].speed: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(error_of("scenario: SD\nzones:\n  - s_begin: 1\n    s_end: 3\n").find("zones[0].kind: a zone needs a kind"),
            std::string::npos);
  EXPECT_NE(error_of("scenario: SD\nzones:\n  - kind: x\n    s_end: 3\n").find("a zone needs s_begin and s_end"),
            std::string::npos);
  EXPECT_NE(error_of("scenario: SD\nzones: 5\n").find("zones: expected a list"), std::string::npos);
  const std::string twice = error_of(
      "scenario: SD\nzones:\n  - {kind: x, s_begin: 1, s_end: 2}\n  - {kind: y, id: 0, s_begin: 1, s_end: 2}\n");
  EXPECT_NE(twice.find("zone id 0 is used twice"), std::string::npos) << twice;
}

TEST(ScenarioParser, WrongTypesAreNamed) {
  EXPECT_FALSE(parse_scenario("scenario: AL\nsimulation:\n  observe_friction: false\n").simulation.observe_friction);
  EXPECT_TRUE(parse_scenario("scenario: AL\n").simulation.observe_friction);
  const std::string flag = error_of("scenario: AL\nsimulation:\n  observe_friction: yes\n");
  EXPECT_NE(flag.find("t.yaml:3:21: simulation.observe_friction: expected true or false"), std::string::npos) << flag;
  const std::string e = error_of("scenario: AL\nroad:\n  lanes: two\n");
  EXPECT_NE(e.find("t.yaml:3:10: road.lanes: expected an integer, got 'two'"), std::string::npos) << e;
  const std::string f = error_of("scenario: OA\nego:\n  speed: [1, 2]\n");
  EXPECT_NE(f.find("t.yaml:3:10: ego.speed: expected a number"), std::string::npos) << f;
  const std::string g = error_of("scenario: OA\nparallel_traffic:\n  count: [2.5, 3]\n");
  EXPECT_NE(g.find("parallel_traffic.count[0]: expected an integer"), std::string::npos) << g;
  const std::string h = error_of("scenario: SD\nroad: 5\n");
  EXPECT_NE(h.find("t.yaml:2:7: road: expected a mapping"), std::string::npos) << h;
}

TEST(ScenarioParser, OutOfRangeValuesAreNamed) {
  const std::string a = error_of("scenario: OA\nobstacles:\n  extra_probability: 1.5\n");
  EXPECT_NE(a.find("t.yaml:3:22: obstacles.extra_probability: value 1.5 is out of range [0, 1]"),
            std::string::npos) << a;
  const std::string b = error_of("scenario: AL\nlead:\n  gap: [40, 25]\n");
  EXPECT_NE(b.find("lead.gap: min 40 is greater than max 25"), std::string::npos) << b;
  const std::string c = error_of("scenario: AL\nego:\n  lane: 2\n");
  EXPECT_NE(c.find("ego.lane: the road has only 2 lanes"), std::string::npos) << c;
  const std::string d = error_of("scenario: TI\nroad:\n  turn_radius: 6.0\n");
  EXPECT_NE(d.find("road.turn_radius: must lie in"), std::string::npos) << d;
  const std::string e = error_of("scenario: SD\nsimulation:\n  plant_step: 0.003\n");
  EXPECT_NE(e.find("simulation.plant_step: must divide control_period"), std::string::npos) << e;
  const std::string f = error_of("scenario: SD\nego:\n  speed: .nan\n");
  EXPECT_NE(f.find("ego.speed: expected a finite number"), std::string::npos) << f;
  // Obstacles the ranges may place so far that success lies beyond the road's end.
  const std::string g = error_of("scenario: OA\nroad:\n  length: 420\n");
  EXPECT_NE(g.find("end.beyond_last_obstacle: the farthest obstacle the ranges allow (X = 410 m) plus this must "
                   "lie before road.length (420 m)"),
            std::string::npos) << g;
  EXPECT_EQ(error_of("scenario: OA\nroad:\n  length: 431\n"), "<no error>");
}

TEST(ScenarioParser, ScenarioKindIsRequiredAndChecked) {
  EXPECT_NE(error_of("name: x\n").find("t.yaml: scenario: missing"), std::string::npos);
  EXPECT_NE(error_of("scenario: XY\n").find("t.yaml:1:11: scenario: unknown scenario 'XY'"),
            std::string::npos)
      << error_of("scenario: XY\n");
  EXPECT_NE(error_of("scenario: AL\nroad: [1\n").find("t.yaml:"), std::string::npos);
  EXPECT_THROW(load_scenario("/nonexistent/x.yaml"), ScenarioError);
}

TEST(ScenarioParser, DuplicateKeysAreNamedNotIgnored) {
  const std::string e = error_of("scenario: SD\nroad:\n  width: 6\n  width: 60\n");
  EXPECT_NE(e.find("t.yaml:4:3: road.width: duplicate key (first at line 3)"), std::string::npos) << e;
  const std::string top = error_of("scenario: SD\nname: x\nscenario: AL\n");
  EXPECT_NE(top.find("t.yaml:3:1: scenario: duplicate key (first at line 1)"), std::string::npos) << top;
}

TEST(ScenarioParser, AKeyThatIsNotANameIsAScenarioError) {
  // Found by fuzzing (fuzz/crashes/scenario/): a YAML exception escaped the parser.
  const std::string e = error_of("scenario: SD\nroad:\n  ? [a, b]\n  : 1\n");
  EXPECT_NE(e.find("t.yaml:3:5: road: a key must be a name"), std::string::npos) << e;
}

TEST(ScenarioParser, ANameThatIsNotASafeFileNameIsRefused) {
  // The name is part of the replay's file name: "../" would write outside the results directory.
  const std::string e = error_of("scenario: SD\nname: ../../etc/x\n");
  EXPECT_NE(e.find("t.yaml:2:7: name: '../../etc/x' starts with '.'"), std::string::npos) << e;
  EXPECT_NE(error_of("scenario: SD\nname: a/b\n").find("has a character other than"), std::string::npos);
  EXPECT_NE(error_of("scenario: SD\nname: ''\n").find("name: '' is empty"), std::string::npos);
  EXPECT_EQ(parse_scenario("scenario: SD\nname: SD-wide_2.0\n").name, "SD-wide_2.0");
}

TEST(ScenarioParser, TheDefinitionHashIsOfTheValuesNotTheLayout) {
  const std::string sd = builtin_scenario(ScenarioKind::kSD).definition_hash;
  EXPECT_EQ(sd.size(), 16u);
  EXPECT_EQ(load_scenario(std::string(MPCB_SCENARIO_DIR) + "/SD.yaml").definition_hash, sd);
  EXPECT_EQ(parse_scenario("# a comment\nroad: {width: 6.0}\nscenario: SD\n").definition_hash, sd);
  EXPECT_NE(parse_scenario("scenario: SD\nroad: {width: 6.5}\n").definition_hash, sd);
  EXPECT_NE(parse_scenario("scenario: SD\nname: SD2\n").definition_hash, sd);
  EXPECT_NE(builtin_scenario(ScenarioKind::kAL).definition_hash, sd);
}

TEST(ScenarioParser, PhysicallyMeaninglessOrUnboundedValuesAreRefused) {
  const std::string mass = error_of("scenario: SD\nego_vehicle:\n  mass: 1e-300\n");
  EXPECT_NE(mass.find("t.yaml:3:9: ego_vehicle.mass: value 1e-300 is out of range [50, 100000]"), std::string::npos)
      << mass;
  // A drive that can never end (no agents, speed 0) is bounded by its time limit.
  const std::string endless = error_of("scenario: SD\nend:\n  time_limit: 1e6\n");
  EXPECT_NE(endless.find("end.time_limit: value 1e+06 is out of range (0, 600]"), std::string::npos) << endless;
  const std::string samples =
      error_of("scenario: TI\nsimulation:\n  occupancy_horizon: 100\n  occupancy_step: 0.001\n");
  EXPECT_NE(samples.find("simulation.occupancy_step: occupancy_horizon / occupancy_step is 100000 samples"),
            std::string::npos)
      << samples;
  EXPECT_NE(error_of("scenario: AL\nroad:\n  length: 1e12\n").find("road.length: value 1e+12 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("scenario: SD\nagents:\n  pedestrian_radius: 1e-9\n").find("agents.pedestrian_radius"),
            std::string::npos);
}

TEST(ScenarioParser, ADirectoryOrADeviceIsNotAScenarioFile) {
  const std::string dir = ::testing::TempDir();
  try {
    load_scenario(dir);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + ": is a directory"), std::string::npos) << e.what();
  }
  try {
    load_scenario("/dev/zero");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: is not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mpcb::sim

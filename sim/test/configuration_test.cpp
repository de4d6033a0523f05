// The whole configuration: config/default.yaml equals the struct defaults in every key; the
// sections of the solver, Aggregator, gap acceptance, builder and controller are read strictly;
// --set assignments.
#include "sim/batch/configuration.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "config_io/test/text_edit.hpp"

namespace mpcb::sim {
namespace {

using config_io::testing::expect_contains;

std::string default_text() { return config_io::testing::file_text(MPCB_DEFAULT_CONFIG); }

std::string edited(const std::string& from, const std::string& to, int& line, const std::string& after = "") {
  return config_io::testing::edited(default_text(), from, to, line, after);
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    (void)parse_configuration(text, "test.yaml", sets);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

void expect_same(const std::vector<config_io::Entry>& a, const std::vector<config_io::Entry>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(config_io::to_text(a[i].value), config_io::to_text(b[i].value)) << a[i].key;
  }
}

TEST(Configuration, DefaultFileEqualsTheStructDefaultsInEveryKey) {
  const MpcControllerSettings file = load_configuration(MPCB_DEFAULT_CONFIG);
  const MpcControllerSettings code;
  EXPECT_TRUE(file.builder.primitives == code.builder.primitives);
  expect_same(configuration_entries(file), configuration_entries(code));
  // The builder's solver defaults, not solver::Settings' own.
  EXPECT_EQ(file.builder.solver.evaluation_budget, 12);
  EXPECT_EQ(file.builder.solver.newton_forcing, 0.1);
  EXPECT_EQ(file.builder.solver.restart_residual, 1e4);
  EXPECT_EQ(file.builder.solver.constraint_curvature, ocp::ConstraintCurvature::kExact);
  EXPECT_TRUE(file.builder.gap_acceptance.enabled);
  EXPECT_EQ(file.max_fallback_cycles, 500);
  EXPECT_EQ(file.builder.primitives.source, MPCB_DEFAULT_CONFIG);
}

TEST(Configuration, EveryKeyIsListedOnce) {
  const auto list = configuration_entries({});
  std::vector<std::string> keys;
  for (const auto& e : list) keys.push_back(e.key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
  for (const char* k : {"solver.zeta", "solver.constraint_curvature", "aggregator.kbm_max_speed",
                        "aggregator.hysteresis", "gap_acceptance.enabled", "gap_acceptance.zones.time_after",
                        "gap_acceptance.lane_change.min_gap", "builder.task_change_newton_iterations",
                        "controller.max_fallback_cycles", "controller.prediction_stride", "primitives.lk.q_y"}) {
    EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), std::string(k))) << k;
  }
  // Derived by the builder, not configured.
  for (const char* k : {"solver.steps", "solver.dt", "solver.input_bounds"}) {
    EXPECT_FALSE(std::binary_search(keys.begin(), keys.end(), std::string(k))) << k;
  }
}

TEST(Configuration, BuiltInDefaultsReadBackExactly) {
  const MpcControllerSettings d = load_configuration("");
  expect_same(configuration_entries(d), configuration_entries({}));
  EXPECT_EQ(d.builder.primitives.source, "<defaults>");
}

TEST(Configuration, NewSectionsAreRead) {
  int line = 0;
  MpcControllerSettings s =
      parse_configuration(edited("constraint_curvature: exact", "constraint_curvature: gauss-newton", line), "x.yaml");
  EXPECT_EQ(s.builder.solver.constraint_curvature, ocp::ConstraintCurvature::kGaussNewton);
  s = parse_configuration(edited("  enabled: true ", "  enabled: false ", line, "gap_acceptance:"), "x.yaml");
  EXPECT_FALSE(s.builder.gap_acceptance.enabled);
  EXPECT_TRUE(s.builder.gap_acceptance.zones.enabled);
  s = parse_configuration(edited("kbm_max_speed: 5.0", "kbm_max_speed: 6.5", line), "x.yaml");
  EXPECT_EQ(s.builder.aggregator.kbm_max_speed, 6.5);
  s = parse_configuration(edited("max_fallback_cycles: 500", "max_fallback_cycles: 3", line), "x.yaml");
  EXPECT_EQ(s.max_fallback_cycles, 3);
}

TEST(Configuration, BadValuesNameFileLineAndKey) {
  struct Case {
    const char* from;
    const char* to;
    const char* after;
    const char* message;
  };
  const Case cases[] = {
      {"  zeta: 100.0", "  zeta: fast", "", "key 'solver.zeta': expected a number, got 'fast'"},
      {"constraint_curvature: exact", "constraint_curvature: newton", "",
       "key 'solver.constraint_curvature': expected one of exact, gauss-newton, got 'newton'"},
      {"    enabled: true", "    enabled: yes", "  zones:",
       "key 'gap_acceptance.zones.enabled': expected true or false, got 'yes'"},
      {"hysteresis: 0.25", "hysteresis: 9.0", "", "key 'aggregator.hysteresis': must be at most kbm_max_speed"},
      {"threads: 1", "threads: 3", "", "key 'solver.threads': must be in [1, 2], got 3"},
      {"evaluation_budget: 12", "evaluation_budget: 1", "",
       "key 'solver.evaluation_budget': must be 0 (unbounded) or at least 2"},
      {"prediction_stride: 10", "prediction_stride: 0", "",
       "key 'controller.prediction_stride': must be in [1, 1000000], got 0"},
      {"task_change_newton_iterations: 2", "task_change_newton_iterations: -1", "",
       "key 'builder.task_change_newton_iterations': must be in [0, 1000000], got -1"},
      {"    follow_gap: 20.0", "    follow_gap: -2", "", "key 'gap_acceptance.lane_change.follow_gap': must be > 0, got -2"},
      {"crossing_heading: 0.6", "crossing_heading: 2.0", "", "key 'aggregator.crossing_heading': must be below π/2"},
  };
  for (const Case& c : cases) {
    int line = 0;
    const std::string msg = error_of(edited(c.from, c.to, line, c.after));
    expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
    expect_contains(msg, c.message);
  }
}

TEST(Configuration, UnknownKeysAndSectionsNameFileLineAndKey) {
  int line = 0;
  std::string msg = error_of(edited("  kmax: 10", "  k_max: 10", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "key 'solver.k_max': unknown key 'k_max' in 'solver'");
  msg = error_of(edited("    join_gap: 1.0", "    join_gap: 1.0\n    join_gapp: 1.0", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line + 1) + ":");
  expect_contains(msg, "key 'gap_acceptance.zones.join_gapp': unknown key");
  msg = error_of(default_text() + "planner:\n  horizon: 5\n");
  expect_contains(msg, "unknown section 'planner' in the top level");
  expect_contains(msg, "known: horizon, vehicle, limits, reference_line, footprint, cost, primitives, solver, "
                       "aggregator, gap_acceptance, builder, controller");
}

TEST(Configuration, MissingKeysAndSectionsAreNamed) {
  int line = 0;
  std::string msg = error_of(edited("  max_crossing: 3 ", "  # max_crossing removed ", line));
  expect_contains(msg, "test.yaml:");
  expect_contains(msg, "key 'aggregator.max_crossing': missing (required)");
  msg = error_of(edited("\ncontroller:", "\ncontrollers:", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line + 1) + ":");
  expect_contains(msg, "unknown section 'controllers'");
  const std::string text = default_text();
  msg = error_of(text.substr(0, text.find("\n# MPC Builder (builder")));
  expect_contains(msg, "key 'builder': missing (required)");
}

TEST(Configuration, SetOverridesAValueBeforeItIsChecked) {
  const MpcControllerSettings s = load_configuration(
      MPCB_DEFAULT_CONFIG, {"gap_acceptance.enabled=false", "solver.zeta=50", "primitives.lk.q_y=2.5",
                            "solver.constraint_curvature=gauss-newton"});
  EXPECT_FALSE(s.builder.gap_acceptance.enabled);
  EXPECT_EQ(s.builder.solver.zeta, 50.0);
  EXPECT_EQ(s.builder.primitives.lk.q_y, 2.5);
  EXPECT_EQ(s.builder.solver.constraint_curvature, ocp::ConstraintCurvature::kGaussNewton);
  // On the built-in defaults too.
  EXPECT_EQ(load_configuration("", {"controller.max_fallback_cycles=4"}).max_fallback_cycles, 4);
}

TEST(Configuration, SetErrorsNameTheAssignment) {
  std::string msg = error_of(default_text(), {"gap_acceptance.enable=false"});
  expect_contains(msg, "--set gap_acceptance.enable=false: key 'gap_acceptance.enable' is unknown");
  expect_contains(msg, "known in 'gap_acceptance': enabled, release_extra, zones, lane_change");
  msg = error_of(default_text(), {"nowhere.x=1"});
  expect_contains(msg, "key 'nowhere.x' is unknown (known in the top level: horizon, vehicle,");
  msg = error_of(default_text(), {"gap_acceptance.zones=1"});
  expect_contains(msg, "key 'gap_acceptance.zones' is a section, not a value");
  msg = error_of(default_text(), {"solver.zeta"});
  expect_contains(msg, "--set 'solver.zeta': expected key=value");
  msg = error_of(default_text(), {"solver.zeta=-1"});
  expect_contains(msg, "test.yaml, --set solver.zeta=-1: key 'solver.zeta': must be > 0, got -1");
  msg = error_of(default_text(), {"gap_acceptance.enabled=off"});
  expect_contains(msg, "--set gap_acceptance.enabled=off: key 'gap_acceptance.enabled': expected true or false");
}

TEST(Configuration, HashIsOfEveryValue) {
  const auto defaults = configuration_entries({});
  const std::string h = config_io::configuration_hash(defaults);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, config_io::configuration_hash(configuration_entries(load_configuration(MPCB_DEFAULT_CONFIG))));
  EXPECT_NE(h, config_io::configuration_hash(configuration_entries(load_configuration("", {"gap_acceptance.enabled=false"}))));
  EXPECT_NE(h, config_io::configuration_hash(configuration_entries(load_configuration("", {"solver.zeta=100.000001"}))));
}

}  // namespace
}  // namespace mpcb::sim

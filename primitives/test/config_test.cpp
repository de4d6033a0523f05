// config/default.yaml loads and equals the struct's defaults; bad input names file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config_io/strict_yaml.hpp"
#include "config_io/test/text_edit.hpp"
#include "primitives/config.hpp"

namespace mpcb::primitives {
namespace {

using config_io::testing::expect_contains;

std::string default_text() { return config_io::testing::file_text(MPCB_DEFAULT_CONFIG); }

std::string edited(const std::string& from, const std::string& to, int& line, const std::string& after = "") {
  return config_io::testing::edited(default_text(), from, to, line, after);
}

std::string error_of(const std::string& text, const std::string& source = "test.yaml") {
  try {
    (void)parse_config(text, source);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(Config, DefaultFileEqualsTheStructDefaults) {
  const Config file = load_config(MPCB_DEFAULT_CONFIG);
  const Config code;
  EXPECT_EQ(file.source, MPCB_DEFAULT_CONFIG);
  EXPECT_TRUE(file == code) << "config/default.yaml and primitives/config.hpp disagree";
  EXPECT_EQ(file.horizon.steps, 300);
  EXPECT_EQ(file.horizon.dt, 0.01);
  EXPECT_EQ(file.vehicle.cornering_stiffness_front, 80000.0);
  EXPECT_EQ(file.footprint.ego_circles, 3);
  EXPECT_EQ(file.cv.speed.range, 20.0);
  // Every key, compared as the shortest text of its value (equal text ⇔ equal double).
  Config a = file, b = code;
  const auto listed = [](Config& c) { return config_io::entries([&](config_io::Fields& f) { describe(f, c); }); };
  const auto from_file = listed(a), from_code = listed(b);
  ASSERT_EQ(from_file.size(), from_code.size());
  for (std::size_t i = 0; i < from_file.size(); ++i) {
    EXPECT_EQ(from_file[i].key, from_code[i].key);
    EXPECT_EQ(config_io::to_text(from_file[i].value), config_io::to_text(from_code[i].value)) << from_file[i].key;
  }
}

TEST(Config, ChangedValueIsRead) {
  int line = 0;
  const Config c = parse_config(edited("  steps: 300", "  steps: 120", line), "x.yaml");
  EXPECT_EQ(c.horizon.steps, 120);
  const Config d = parse_config(edited("    q_v: 1.0", "    q_v: 4.5", line), "x.yaml");
  EXPECT_EQ(d.cs.q_v, 4.5);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  int line = 0;
  const std::string msg = error_of(edited("    q_theta: 2.0\n", "    q_thetta: 2.0\n", line, "  lk:"));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'primitives.lk.q_thetta'");
  expect_contains(msg, "unknown key");
}

TEST(Config, UnknownPrimitiveNamesFileLineAndKey) {
  int line = 0;
  const std::string msg = error_of(edited("  cs:", "  cruise:", line, "primitives:"));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "unknown primitive 'cruise'");
  expect_contains(msg, "known: kbm, dbm, lk, avoid, lc, cs, acc, stop, ped, pv, cv");
}

TEST(Config, OtherPartsSectionsAreNotReadHere) {
  // The solver's, the Aggregator's, … sections belong to sim::load_configuration, which checks
  // the set of sections; the primitives' reader reads its own and leaves the others.
  const Config c = parse_config(default_text() + "elsewhere:\n  zeta: 100\n", "x.yaml");
  EXPECT_TRUE(c == Config{});
}

TEST(Config, WrongTypeNamesLineAndKey) {
  int line = 0;
  std::string msg = error_of(edited("  dt: 0.01", "  dt: fast", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'horizon.dt'");
  expect_contains(msg, "expected a number, got 'fast'");
  msg = error_of(edited("  steps: 300", "  steps: 300.5", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "expected an integer");
  msg = error_of(edited("  kbm:                  # kinematic bicycle\n    lag_time: 0.05",
                        "  kbm: 0.05", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'primitives.kbm': expected a map, got '0.05'");
}

TEST(Config, MissingKeyIsNamed) {
  int line = 0;
  const std::string msg = error_of(edited("    d_acc: 20.0 ", "    # d_acc removed ", line));
  expect_contains(msg, "'primitives.acc.d_acc': missing (required)");
  expect_contains(msg, "test.yaml:");
}

TEST(Config, InvalidValuesAreRefusedWithTheKey) {
  int line = 0;
  std::string msg = error_of(edited("    q_jerk: 0.1", "    q_jerk: -0.1", line, "  cs:"));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'primitives.cs.q_jerk': must be ≥ 0");
  msg = error_of(edited("  wheelbase: 2.7", "  wheelbase: 2.8", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'vehicle.wheelbase': must equal l_f + l_r");
  msg = error_of(edited("  a_max: 3.0", "  a_max: -9.0", line));
  expect_contains(msg, "'limits.a_max': must be greater than a_min");
  msg = error_of(edited("  ego_circles: 3", "  ego_circles: 7", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "must be in [1, 4]");
  // Unbounded work and meaningless safety: a million stages, a negative margin.
  msg = error_of(edited("  steps: 300", "  steps: 1000000", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "must be in [1, 10000]");
  msg = error_of(edited("    margin: 0.5         # d_safe^pv", "    margin: -0.5         # d_safe^pv", line));
  expect_contains(msg, "test.yaml:" + std::to_string(line) + ":");
  expect_contains(msg, "'primitives.pv.margin': must be ≥ 0");
}

TEST(Config, SyntaxErrorAndMissingFileNameTheFile) {
  std::string msg = error_of("horizon:\n  steps: [1, 2\n", "broken.yaml");
  expect_contains(msg, "broken.yaml:");
  msg = error_of("", "empty.yaml");
  expect_contains(msg, "empty.yaml");
  try {
    (void)load_config("/nonexistent/mpcb.yaml");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    expect_contains(e.what(), "'/nonexistent/mpcb.yaml'");
  }
}

TEST(Config, LoadConfigReportsThePathOfTheFile) {
  int line = 0;
  const auto path = std::filesystem::temp_directory_path() / ("mpcb_config_test_bad_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path);
    out << edited("    width: 1.8\n", "    width: 1.8\n    margins: 1\n", line, "  pv:");
  }
  try {
    (void)load_config(path.string());
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    expect_contains(e.what(), path.string() + ":" + std::to_string(line + 1) + ":");
    expect_contains(e.what(), "'primitives.pv.margins'");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mpcb::primitives

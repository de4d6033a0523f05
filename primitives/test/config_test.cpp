// config/default.yaml loads and equals the struct's defaults; bad input names file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "primitives/config.hpp"

namespace mpcb::primitives {
namespace {

std::string default_text() {
  std::ifstream in(MPCB_DEFAULT_CONFIG);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The default file with the first occurrence of `from` (after `after`) replaced by `to`; `line`
/// receives the 1-based line of the replacement.
std::string edited(const std::string& from, const std::string& to, int& line,
                   const std::string& after = "") {
  std::string text = default_text();
  const std::size_t start = after.empty() ? 0 : text.find(after);
  EXPECT_NE(start, std::string::npos) << after;
  const std::size_t pos = text.find(from, start);
  EXPECT_NE(pos, std::string::npos) << from;
  line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  text.replace(pos, from.size(), to);
  return text;
}

std::string error_of(const std::string& text, const std::string& source = "test.yaml") {
  try {
    (void)parse_config(text, source);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

void expect_contains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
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

TEST(Config, UnknownTopLevelSection) {
  const std::string msg = error_of(default_text() + "solver:\n  zeta: 100\n");
  expect_contains(msg, "unknown key 'solver' in the top level");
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
  const auto path = std::filesystem::temp_directory_path() / "mpcb_config_test_bad.yaml";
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

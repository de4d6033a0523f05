#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "report/report.hpp"
#include "report/test/fixture.hpp"

namespace fs = std::filesystem;
using namespace mpcb::report;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void dump(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(1); }

/// A fresh fixture results DIR per test (two drives per scenario keep it quick).
class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mpcb_report_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fixture::FixtureOptions o;
    o.drives_per_scenario = 4;
    fixture::write_fixture_results(dir_, o);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Expects write_report to throw ResultsError whose message contains every one of `parts`.
  void expect_error(std::initializer_list<std::string> parts) {
    try {
      write_report(dir_, dir_ / "report.html");
      FAIL() << "no error";
    } catch (const ResultsError& e) {
      for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

}  // namespace

TEST_F(ReportTest, writesSelfContainedHtml) {
  const ReportInfo info = write_report(dir_, dir_ / "out" / "report.html");
  ASSERT_TRUE(fs::exists(info.html));
  const std::string html = slurp(info.html);
  // Offline only: no script or stylesheet is loaded from anywhere.
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(<script[^>]*\bsrc\s*=)", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(<link[^>]*\bhref\s*=\s*["']?https?:)", std::regex::icase)));
  // Every marker was filled, the data and both scripts are in.
  EXPECT_EQ(html.find("/*MPCB:"), std::string::npos);
  EXPECT_EQ(html.find("{{TITLE}}"), std::string::npos);
  EXPECT_NE(html.find("plotly.js v"), std::string::npos);
  EXPECT_NE(html.find("window.mpcbReport"), std::string::npos);
  EXPECT_NE(html.find(R"("scenario":"TI")"), std::string::npos);
  // Only the three script elements of the template close.
  std::size_t closes = 0;
  for (std::size_t p = 0; (p = html.find("</script", p)) != std::string::npos; ++p) ++closes;
  EXPECT_EQ(closes, 3u);
}

TEST_F(ReportTest, defaultChoiceIsASuccessAndEveryFailurePerScenario) {
  const Summary s = load_summary(dir_);
  const std::vector<DriveRef> chosen = default_drives(s);
  for (const ScenarioSummary& sc : s.scenarios) {
    int successes = 0, failures = 0;
    for (const DriveRef& r : chosen) {
      if (r.scenario != sc.name) continue;
      const bool failed = std::any_of(sc.failures.begin(), sc.failures.end(), [&](const Failure& f) { return f.seed == r.seed; });
      (failed ? failures : successes)++;
    }
    EXPECT_EQ(successes, sc.successes > 0 ? 1 : 0) << sc.name;
    EXPECT_EQ(failures, static_cast<int>(sc.failures.size())) << sc.name;
  }
  EXPECT_LE(default_drives(s, 1).size(), chosen.size());
}

TEST_F(ReportTest, namedDrivesAreEmbedded) {
  ReportOptions o;
  o.drives = {"AL_1", "SD_0"};
  const ReportInfo info = write_report(dir_, dir_ / "report.html", o);
  EXPECT_EQ(info.drive_ids, (std::vector<std::string>{"AL_1", "SD_0"}));
  o.drives = {"AL_99"};
  EXPECT_THROW(write_report(dir_, dir_ / "report.html", o), ResultsError);
  o.drives = {"nonsense"};
  EXPECT_THROW(write_report(dir_, dir_ / "report.html", o), ResultsError);
}

TEST_F(ReportTest, missingDirOrSummaryIsNamed) {
  try {
    write_report(dir_ / "nope", dir_ / "report.html");
    FAIL();
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("not a directory"), std::string::npos);
  }
  fs::remove(dir_ / "summary.json");
  expect_error({"summary.json", "missing"});
}

TEST_F(ReportTest, malformedSummaryNamesTheField) {
  const json clean = json::parse(slurp(dir_ / "summary.json"));
  json s = clean;
  s["scenarios"]["OA"]["success_rate"] = "high";
  dump(dir_ / "summary.json", s);
  expect_error({"summary.json", "scenarios.OA.success_rate", "expected a number, got a string"});

  s["scenarios"]["OA"]["success_rate"] = 1.0;
  s["scenarios"]["TI"]["failures"] = json::array({{{"seed", 3}}});
  dump(dir_ / "summary.json", s);
  expect_error({"scenarios.TI.failures[0].reason", "missing field"});

  s = json::parse(slurp(dir_ / "summary.json"));
  s["scenarios"]["AL"].erase("by_state_dim");
  dump(dir_ / "summary.json", s);
  expect_error({"scenarios.AL.by_state_dim", "missing field"});

  s = clean;
  s["scenarios"]["SD"]["fallback"]["per_drive"] = json::array({{{"seed", "3"}, {"cycles", 7}}});
  dump(dir_ / "summary.json", s);
  expect_error({"scenarios.SD.fallback.per_drive[0].seed", "expected an integer, got a string"});

  s = clean;
  s["base_seed"] = -4;
  dump(dir_ / "summary.json", s);
  expect_error({"summary.json", "base_seed", "must not be negative"});

  std::ofstream(dir_ / "summary.json") << "{ not json";
  expect_error({"summary.json", "not valid JSON"});
}

TEST_F(ReportTest, malformedDriveLogNamesFileAndField) {
  const fs::path al0 = dir_ / "drives" / "AL_0.json";
  json d = json::parse(slurp(al0));
  d["frames"][5]["ego"].erase("yaw");
  dump(al0, d);
  expect_error({"AL_0.json", "frames[5].ego.yaw", "missing field"});

  d = json::parse(slurp(dir_ / "drives" / "AL_1.json"));
  d["seed"] = 0;
  d["frames"][2]["agents"][0]["id"] = 999;
  dump(al0, d);
  expect_error({"AL_0.json", "frames[2].agents[0].id", "not declared"});

  d["frames"][2]["agents"][0]["id"] = d["agents"][0]["id"];
  d["map"]["lanes"][0]["left"] = json::array({{1.0}});
  dump(al0, d);
  expect_error({"AL_0.json", "map.lanes[0].left"});

  fs::remove(al0);
  expect_error({"AL_0.json", "cannot open"});
}

TEST_F(ReportTest, baselineRowAndConfigurationDifferencesAreEmbedded) {
  // Two runs of the same drives, the baseline with gap acceptance off.
  const json ours_config = {{"gap_acceptance", {{"enabled", true}, {"release_extra", 0.3}}}, {"solver", {{"zeta", 100.0}}}};
  json base_config = ours_config;
  base_config["gap_acceptance"]["enabled"] = false;
  const fs::path base = dir_ / "paper-setup";
  fixture::FixtureOptions o;
  o.drives_per_scenario = 4;
  fixture::write_fixture_results(base, o);
  json s = json::parse(slurp(dir_ / "summary.json"));
  s["configuration_hash"] = "00000000000000aa";
  s["configuration"] = ours_config;
  dump(dir_ / "summary.json", s);
  json b = json::parse(slurp(base / "summary.json"));
  b["configuration_hash"] = "00000000000000bb";
  b["configuration"] = base_config;
  b["scenarios"]["AL"]["successes"] = 1;
  dump(base / "summary.json", b);

  EXPECT_EQ(configuration_differences(ours_config, base_config), std::vector<std::string>{"gap_acceptance.enabled"});
  EXPECT_EQ(configuration_value(base_config, "gap_acceptance.enabled"), json(false));
  EXPECT_TRUE(configuration_value(base_config, "gap_acceptance.nothing").is_null());

  ReportOptions options;
  options.baseline = base;
  const ReportInfo info = write_report(dir_, dir_ / "report.html", options);
  EXPECT_EQ(info.configuration_hash, "00000000000000aa");
  EXPECT_EQ(info.baseline_configuration_hash, "00000000000000bb");
  EXPECT_EQ(info.baseline_label, "paper's set-up (gap acceptance off)");
  const std::string html = slurp(info.html);
  EXPECT_NE(html.find(R"("differences":[{"baseline":false,"key":"gap_acceptance.enabled","ours":true}])"), std::string::npos);
  EXPECT_NE(html.find(R"x("label":"paper's set-up (gap acceptance off)")x"), std::string::npos);

  // A baseline that is not the paper's set-up is not labelled so.
  b["configuration"] = ours_config;
  dump(base / "summary.json", b);
  EXPECT_EQ(write_report(dir_, dir_ / "report.html", options).baseline_label, "baseline");
  options.baseline_label = "old solver";
  EXPECT_EQ(write_report(dir_, dir_ / "report.html", options).baseline_label, "old solver");

  // A recorded hash needs its configuration.
  s.erase("configuration");
  dump(dir_ / "summary.json", s);
  expect_error({"summary.json", "configuration", "missing field"});
}

TEST_F(ReportTest, missingFrontEndSaysRunNpmCi) {
  ReportOptions o;
  o.web_dir = dir_ / "web";
  fs::create_directories(o.web_dir);
  try {
    write_report(dir_, dir_ / "report.html", o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("npm ci"), std::string::npos) << e.what();
  }
}

TEST(Fixture, drivesAreInTheDocumentedFormatAndMove) {
  for (const char* sc : {"AL", "OA", "TI", "SD"}) {
    const fs::path f = fs::temp_directory_path() / (std::string("mpcb_fixture_") + sc + "_" + std::to_string(::getpid()) + ".json");
    const json d = fixture::make_drive(sc, 0);
    dump(f, d);
    const json v = load_drive(f, f.string());  // validates
    const json& fr = v["frames"];
    ASSERT_GT(fr.size(), 20u) << sc;
    EXPECT_GT(std::hypot(fr.back()["ego"]["x"].get<double>() - fr[0]["ego"]["x"].get<double>(),
                         fr.back()["ego"]["y"].get<double>() - fr[0]["ego"]["y"].get<double>()),
              30.0)
        << sc;
    std::set<std::string> sets;
    for (const json& x : fr) sets.insert(x["primitives"].get<std::string>());
    EXPECT_GE(sets.size(), 2u) << sc << ": the primitive set should change during the drive";
    EXPECT_TRUE(fr[0]["predicted"].contains("ego")) << sc;
    fs::remove(f);
  }
}

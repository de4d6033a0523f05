#include "report/comparison.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "report/test/fixture.hpp"

namespace mpcb::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(Comparison, WilsonIntervalOfKnownRates) {
  const RateInterval r = wilson_interval(98, 100);
  EXPECT_NEAR(r.low, 0.92999, 1e-5);
  EXPECT_NEAR(r.high, 0.99450, 1e-5);
  const RateInterval all = wilson_interval(100, 100);  // all successes: not [1, 1]
  EXPECT_NEAR(all.low, 0.96301, 1e-5);
  EXPECT_EQ(all.high, 1.0);
  const RateInterval none = wilson_interval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.27754, 1e-5);
  const RateInterval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(Comparison, McNemarExactPValue) {
  EXPECT_DOUBLE_EQ(mcnemar_p_value(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_p_value(0, 3), 0.25);                  // 2 · 1/8
  EXPECT_DOUBLE_EQ(mcnemar_p_value(7, 1), mcnemar_p_value(1, 7));  // two-sided
  EXPECT_NEAR(mcnemar_p_value(1, 7), 2.0 * 9.0 / 256.0, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemar_p_value(4, 4), 1.0);
  EXPECT_LT(mcnemar_p_value(0, 20), 2e-6);
  EXPECT_NEAR(mcnemar_p_value(1000, 1000), 1.0, 1e-9);  // large counts stay finite
}

/// A and B: the fixture's results; B's summary edited. Returns B's summary.json as JSON.
class TwoRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mpcb_comparison_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fixture::write_fixture_results(root_ / "a", {.drives_per_scenario = 6, .base_seed = 0, .scenarios = {"TI", "SD"}});
    fs::create_directories(root_ / "b");
    std::ifstream in(root_ / "a" / "summary.json");
    b_ = json::parse(in);
  }
  void TearDown() override { fs::remove_all(root_); }
  Summary a() const { return load_summary(root_ / "a"); }
  Summary b() const {
    std::ofstream(root_ / "b" / "summary.json") << b_.dump();
    return load_summary(root_ / "b");
  }
  std::vector<long long> failures_of(const json& summary, const std::string& name) const {
    std::vector<long long> seeds;
    for (const json& f : summary.at("scenarios").at(name).at("failures")) seeds.push_back(f.at("seed").get<long long>());
    return seeds;
  }
  fs::path root_;
  json b_;
};

TEST_F(TwoRuns, PairsTheDrivesByTheirSeeds) {
  json& sd = b_["scenarios"]["SD"];
  const std::vector<long long> failed = failures_of(b_, "SD");
  ASSERT_FALSE(failed.empty()) << "the fixture fails some SD drives";
  // B: the first failure of A fixed, a drive that passed in A broken.
  long long passed = 0;
  while (std::find(failed.begin(), failed.end(), passed) != failed.end()) ++passed;
  json failures = sd["failures"];
  failures.erase(failures.begin());
  failures.push_back({{"seed", passed}, {"reason", "collision:pedestrian/1"}});
  sd["failures"] = failures;
  sd["fallback"] = {{"cycles", 7}, {"drives", 1}, {"longest_cycles", 7}, {"per_drive", {{{"seed", 2}, {"cycles", 7}, {"longest", 7}}}}};
  const Comparison c = compare_runs(a(), b());
  ASSERT_EQ(c.scenarios.size(), 2u);
  const ScenarioComparison& ti = c.scenarios[0].name == "TI" ? c.scenarios[0] : c.scenarios[1];
  const ScenarioComparison& s = c.scenarios[0].name == "SD" ? c.scenarios[0] : c.scenarios[1];
  EXPECT_TRUE(ti.fixed.empty() && ti.broken.empty());
  EXPECT_EQ(ti.p_value, 1.0);
  EXPECT_EQ(s.drives, 6);
  EXPECT_EQ(s.fixed, std::vector<long long>{failed.front()});
  EXPECT_EQ(s.broken, std::vector<long long>{passed});
  EXPECT_EQ(s.successes_a, s.successes_b);
  EXPECT_EQ(s.p_value, 1.0);
  EXPECT_EQ(s.fallback_b, 7);
  const std::string table = comparison_table(c, "A", "B");
  EXPECT_NE(table.find("SD fixed (fail in A only): " + std::to_string(failed.front())), std::string::npos) << table;
  EXPECT_NE(table.find("SD broken (fail in B only): " + std::to_string(passed)), std::string::npos) << table;
  EXPECT_EQ(comparison_json(c)["scenarios"]["SD"]["broken"], json::array({passed}));
}

TEST_F(TwoRuns, ComparesOnlyTheSeedsBothDrove) {
  // B drove seeds 3…8: A's failures below 3 and B's above 5 are outside the common range.
  b_["base_seed"] = 3;
  for (auto& [name, sc] : b_["scenarios"].items()) sc["failures"] = json::array({{{"seed", 8}, {"reason", "timeout"}}});
  const Comparison c = compare_runs(a(), b());
  for (const ScenarioComparison& s : c.scenarios) {
    EXPECT_EQ(s.first_seed, 3);
    EXPECT_EQ(s.drives, 3);
    EXPECT_TRUE(s.broken.empty());
    EXPECT_EQ(s.successes_b, 3);
  }
}

TEST_F(TwoRuns, RefusesIncompleteOrDisjointRuns) {
  const auto expect_refused = [&](const std::string& why) {
    try {
      compare_runs(a(), b());
      ADD_FAILURE() << "compared, expected a refusal: " << why;
    } catch (const ResultsError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    b_ = json::parse(std::ifstream(root_ / "a" / "summary.json"));
  };
  b_["scenarios"]["SD"]["drives"] = 5;
  b_["scenarios"]["SD"]["successes"] = 5 - static_cast<long long>(failures_of(b_, "SD").size());
  b_["scenarios"]["SD"]["success_rate"] = 0.5;
  expect_refused("scenario SD: run B drove 5 of 6 drives");
  b_["base_seed"] = 100;
  expect_refused("have no drive in common");
  json renamed = json::object();
  renamed["AL"] = b_["scenarios"]["SD"];
  b_["scenarios"] = renamed;
  expect_refused("no scenario in common");
}

}  // namespace
}  // namespace mpcb::report

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "sim/batch/scenario_summary.hpp"

namespace mpcb::sim {
namespace {

TEST(TimingHistogram, QuantilesWithinABinAndExactMeanAndMax) {
  TimingHistogram h;
  std::vector<double> v;
  std::mt19937 rng(3);
  std::lognormal_distribution<double> d(-1.0, 0.8);
  for (int i = 0; i < 20000; ++i) {
    v.push_back(d(rng));
    h.add(v.back());
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  EXPECT_NEAR(h.mean(), sum / static_cast<double>(v.size()), 1e-12);
  EXPECT_EQ(h.max(), v.back());
  for (double q : {0.5, 0.9, 0.99}) {
    const double exact = v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1];
    EXPECT_NEAR(h.quantile(q) / exact, 1.0, 0.011) << "q = " << q;
  }
  EXPECT_THROW(h.add(std::nan("")), std::invalid_argument);
  EXPECT_THROW(h.add(-1.0), std::invalid_argument);
}

ScenarioSummary shard(int first_seed, int drives) {
  ScenarioSummary s;
  for (int i = first_seed; i < first_seed + drives; ++i) {
    for (int c = 0; c < 10; ++c) s.add_cycle(8 + 4 * (c % 3), 0.01 * (i + 1), 0.1 * (c + 1), 0.2 * (c + 1), 2 + (c + i) % 5);
    const bool ok = i % 4 != 1;
    // Seed 5 failed on safety, and a safe plan existed; seed 1 timed out, and no plan that
    // completes the task was found.
    SafePlanVerdict verdict;
    if (i == 5) verdict = {true, true, 3.5, 8.0, 0.4, 2, "found from keeping the speed", {PlanNode{}}};
    if (i == 1) verdict = {true, false, 22.0, 8.0, 0.0, 4, "iteration limit", {}, "in lane 1", 3.0};
    s.add_drive(static_cast<std::uint64_t>(i), ok, ok ? "" : (i == 5 ? "collision:vehicle/2" : "timeout"),
                {"KBM", "LK"}, {"{KBM, LK, CS}", i % 2 ? "{KBM, LK, CS, PV}" : "{KBM, LK, CS}"}, "", verdict);
    s.add_fallback(static_cast<std::uint64_t>(i), i % 3 == 0 ? 0 : 10 * i, 3 * i);  // none when 0
  }
  return s;
}

TEST(ScenarioSummary, ShardsMergeIntoTheWholeRun) {
  const ScenarioSummary whole = shard(0, 8);
  ScenarioSummary merged = shard(4, 4);
  merged.merge(ScenarioSummary::from_json(shard(0, 4).to_json(true)));  // through JSON, as mpcb merge does
  // Counts and sets merge exactly; sums of timings up to the order of addition.
  nlohmann::json a = merged.to_json(false), b = whole.to_json(false);
  for (const char* key : {"drives", "successes", "success_rate", "failures", "safe_plan", "fallback",
                          "primitives_used", "mpc_sets"}) {
    EXPECT_EQ(a[key], b[key]) << key;
  }
  // The hindsight verdict goes with its failure (without the plan) and is counted.
  EXPECT_EQ(b["safe_plan"], (nlohmann::json{{"checked", 2}, {"existed", 1}}));
  EXPECT_EQ(b["failures"][0]["safe_plan"]["goal"], "in lane 1");  // a timeout's search
  EXPECT_EQ(b["failures"][0]["safe_plan"]["beyond"], 3.0);
  EXPECT_EQ(b["failures"][1]["safe_plan"].count("goal"), 0u);  // a safety failure's
  EXPECT_EQ(b["failures"][1]["safe_plan"]["from_time"], 3.5);
  EXPECT_EQ(b["failures"][1]["safe_plan"]["status"], "found from keeping the speed");
  EXPECT_TRUE(whole.failures()[1].safe_plan.plan.empty());
  // Fallback cycles: drives 1, 2, 4, 5, 7 had some (seeds 0, 3, 6 none).
  EXPECT_EQ(b["fallback"]["drives"], 5);
  EXPECT_EQ(b["fallback"]["cycles"], 10 * (1 + 2 + 4 + 5 + 7));
  EXPECT_EQ(b["fallback"]["longest_cycles"], 21);
  EXPECT_EQ(b["fallback"]["per_drive"][2], (nlohmann::json{{"seed", 4}, {"cycles", 40}, {"longest", 12}}));
  // Work per cycle is counted exactly: merged statistics equal the whole run's.
  EXPECT_EQ(a["work_per_cycle"], b["work_per_cycle"]);
  EXPECT_EQ(b["work_per_cycle"]["max"], 6);
  for (const char* key : {"build_ms", "solve_ms", "cycle_ms"}) {
    for (const char* stat : {"mean", "p50", "p99", "max"}) {
      EXPECT_NEAR(a[key][stat].get<double>(), b[key][stat].get<double>(), 1e-12) << key << "." << stat;
    }
  }
  ASSERT_EQ(a["by_state_dim"].size(), b["by_state_dim"].size());
  for (std::size_t i = 0; i < a["by_state_dim"].size(); ++i) {
    EXPECT_EQ(a["by_state_dim"][i]["cycles"], b["by_state_dim"][i]["cycles"]);
    EXPECT_EQ(a["by_state_dim"][i]["work_max"], b["by_state_dim"][i]["work_max"]);
    EXPECT_DOUBLE_EQ(a["by_state_dim"][i]["work_mean"].get<double>(), b["by_state_dim"][i]["work_mean"].get<double>());
    EXPECT_NEAR(a["by_state_dim"][i]["solve_mean_ms"].get<double>(),
                b["by_state_dim"][i]["solve_mean_ms"].get<double>(), 1e-12);
  }
  EXPECT_EQ(whole.drives(), 8u);
  EXPECT_EQ(whole.successes(), 6u);
  ASSERT_EQ(whole.failures().size(), 2u);
  EXPECT_EQ(whole.failures()[0].seed, 1u);
  EXPECT_EQ(whole.failures()[1].seed, 5u);
  EXPECT_EQ(whole.mpc_sets().size(), 2u);
  EXPECT_EQ(whole.by_state_dim().at(12).cycles, 8u * 3u);
  EXPECT_NEAR(whole.solve_ms().max(), 1.0, 1e-12);
}

TEST(ScenarioSummary, MalformedJsonIsRejected) {
  nlohmann::json j = shard(0, 2).to_json(true);
  j.erase("histograms");
  EXPECT_THROW(ScenarioSummary::from_json(j), std::invalid_argument);
  j = shard(0, 2).to_json(true);
  j["successes"] = 5;
  EXPECT_THROW(ScenarioSummary::from_json(j), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::sim

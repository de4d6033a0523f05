#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sim/batch/batch_runner.hpp"
#include "sim/test/simple_controller.hpp"

namespace mpcb::sim {
namespace {

/// SD is the shortest drive; the simple controller ends some drives in collisions, so successes
/// and failures both occur.
std::vector<Scenario> short_scenarios() {
  return {default_scenario(ScenarioKind::kSD)};
}

ControllerFactory simple() {
  return [] { return std::make_unique<testing::SimpleController>(VehicleParams{}); };
}

/// The parts of a summary that do not depend on timing.
nlohmann::json outcome_part(const BatchResult& r) {
  nlohmann::json j;
  for (const auto& [name, s] : r.scenarios) {
    nlohmann::json e = s.to_json(false);
    nlohmann::json dims = nlohmann::json::array();
    for (const auto& [dim, t] : s.by_state_dim()) dims.push_back({dim, t.cycles});
    j[name] = {{"drives", e["drives"]},       {"successes", e["successes"]},
               {"failures", e["failures"]},   {"primitives_used", e["primitives_used"]},
               {"mpc_sets", e["mpc_sets"]},   {"cycles_per_dim", dims},
               {"cycles", s.cycle_ms().count()}};
  }
  return j;
}

TEST(BatchRunner, SameSummaryWithOneOrTwoJobs) {
  BatchOptions o;
  o.drives = 4;
  o.base_seed = 10;
  o.jobs = 1;
  const BatchResult one = run_batch(short_scenarios(), o, simple());
  o.jobs = 2;
  const BatchResult two = run_batch(short_scenarios(), o, simple());
  EXPECT_EQ(outcome_part(one), outcome_part(two));
  EXPECT_EQ(one.scenarios.at("SD").drives(), 4u);
}

TEST(BatchRunner, EveryDriveGetsAFreshController) {
  // A controller reused across drives carries state from the worker's earlier drives, and which
  // drives a worker gets depends on timing: the same seed must not depend on either.
  std::atomic<int> made{0};
  const ControllerFactory counting = [&] {
    ++made;
    return std::make_unique<testing::SimpleController>(VehicleParams{});
  };
  BatchOptions o;
  o.drives = 3;
  o.jobs = 2;
  run_batch(short_scenarios(), o, counting);
  EXPECT_EQ(made.load(), 3);
}

TEST(BatchRunner, ShardsPartitionTheRunAndMergeIntoIt) {
  EXPECT_EQ(shard_range(10, 0, 3), std::make_pair(0, 3));
  EXPECT_EQ(shard_range(10, 1, 3), std::make_pair(3, 6));
  EXPECT_EQ(shard_range(10, 2, 3), std::make_pair(6, 10));
  EXPECT_THROW(shard_range(10, 3, 3), std::invalid_argument);
  EXPECT_THROW(shard_range(10, 0, 0), std::invalid_argument);

  BatchOptions o;
  o.drives = 4;
  const BatchResult whole = run_batch(short_scenarios(), o, simple());
  o.shards = 2;
  o.shard = 0;
  BatchResult merged = run_batch(short_scenarios(), o, simple());
  o.shard = 1;
  const BatchResult second = run_batch(short_scenarios(), o, simple());
  for (const auto& [name, s] : second.scenarios) merged.scenarios[name].merge(s);
  EXPECT_EQ(outcome_part(merged), outcome_part(whole));
}

TEST(BatchRunner, WritesFailuresAndTheFirstSuccessAsReplays) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpcb_batch_test";
  std::filesystem::remove_all(dir);
  BatchOptions o;
  o.drives = 4;
  o.jobs = 2;
  o.out = dir;
  const BatchResult r = run_batch(short_scenarios(), o, simple());
  const ScenarioSummary& sd = r.scenarios.at("SD");
  const std::size_t expected = sd.failures().size() + (sd.successes() > 0 ? 1 : 0);
  ASSERT_EQ(r.saved.at("SD").size(), expected);
  for (const std::string& f : r.saved.at("SD")) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::filesystem::remove_all(dir);
}

TEST(BatchRunner, PrimitiveNamesOfASetSummary) {
  EXPECT_EQ(primitives_of_set("{DBM, LC, CS, PV×3, PED}"),
            (std::vector<std::string>{"DBM", "LC", "CS", "PV", "PED"}));
  EXPECT_TRUE(primitives_of_set("{}").empty());
}

TEST(BatchRunner, BadOptionsAreRefused) {
  BatchOptions o;
  o.jobs = 0;
  EXPECT_THROW(run_batch(short_scenarios(), o, simple()), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::sim

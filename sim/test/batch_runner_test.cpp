#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <filesystem>
#include <fstream>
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

/// A fresh, empty directory for one test.
std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mpcb_batch_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(BatchRunner, WritesFailuresAndTheFirstSuccessAsReplays) {
  const std::filesystem::path dir = fresh_dir("replays");
  ResultsDir results(dir);
  BatchOptions o;
  o.drives = 4;
  o.jobs = 2;
  o.results = &results;
  const BatchResult r = run_batch(short_scenarios(), o, simple());
  const ScenarioSummary& sd = r.scenarios.at("SD");
  const std::size_t expected = sd.failures().size() + (sd.successes() > 0 ? 1 : 0);
  ASSERT_EQ(r.saved.at("SD").size(), expected);
  for (const std::string& f : r.saved.at("SD")) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // Every drive has its record; no other replay than the saved ones is left.
  for (std::uint64_t seed = 0; seed < 4; ++seed) EXPECT_TRUE(results.read_record("SD", seed).has_value()) << seed;
  std::size_t replays = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "drives")) replays += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(replays, expected);
  // No record names a replay that is not there (a success's replay replaced by a lower seed's).
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const std::string replay = results.read_record("SD", seed)->replay;
    if (!replay.empty()) EXPECT_TRUE(std::filesystem::exists(dir / replay)) << replay;
  }
}

TEST(BatchRunner, AStoppedRunKeepsItsDrivesAndResumesToTheSameSummary) {
  BatchOptions o;
  o.drives = 4;
  o.base_seed = 10;
  o.jobs = 2;
  const BatchResult whole = run_batch(short_scenarios(), o, simple());

  const std::filesystem::path dir = fresh_dir("resume");
  std::atomic<bool> stop{false};
  {
    ResultsDir results(dir);
    o.results = &results;
    o.stop = &stop;
    o.jobs = 1;
    // Stopped (as by Ctrl-C) when the first drive has ended: no further drive starts.
    const BatchResult first = run_batch(short_scenarios(), o, simple(), [&](const DriveEvent&) { stop = true; });
    EXPECT_FALSE(first.complete);
    EXPECT_EQ(first.driven, 1);
    EXPECT_TRUE(first.scenarios.empty());
    EXPECT_TRUE(results.read_record("SD", 10).has_value());
    EXPECT_FALSE(results.read_record("SD", 11).has_value());
  }
  stop = false;
  ResultsDir results(dir);
  o.results = &results;
  o.jobs = 2;
  o.resume = true;
  const BatchResult resumed = run_batch(short_scenarios(), o, simple());
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.recorded, 1);
  EXPECT_EQ(resumed.driven, 3);
  EXPECT_EQ(outcome_part(resumed), outcome_part(whole));
  // Running it once more drives nothing and gives the same summary, timings included.
  const BatchResult again = run_batch(short_scenarios(), o, simple());
  EXPECT_EQ(again.driven, 0);
  EXPECT_EQ(again.scenarios.at("SD").to_json(true), resumed.scenarios.at("SD").to_json(true));
  EXPECT_EQ(again.saved, resumed.saved);
}

/// The simple controller with a hook called before every step (to stop or to wait in a drive).
class HookedController : public testing::SimpleController {
 public:
  explicit HookedController(std::function<void(int)> hook)
      : SimpleController(VehicleParams{}), hook_(std::move(hook)) {}
  ControlOutput step(const builder::Observation& obs, const builder::TaskCommand& task) override {
    hook_(cycles());
    return SimpleController::step(obs, task);
  }

 private:
  std::function<void(int)> hook_;
};

TEST(BatchRunner, AStopAbandonsADriveInProgressAfterTheGrace) {
  // A drive that would run for minutes must not hold a stopped run: after the grace it is
  // abandoned, not recorded, and the next run drives it again.
  const std::filesystem::path dir = fresh_dir("abandon");
  std::atomic<bool> stop{false};
  std::atomic<int> steps{0};
  const ControllerFactory stopping = [&] {
    return std::make_unique<HookedController>([&](int cycle) {
      ++steps;
      if (cycle == 50) stop = true;
    });
  };
  const auto options = [&](ResultsDir& results, double grace) {
    BatchOptions o;
    o.drives = 2;
    o.results = &results;
    o.stop = &stop;
    o.stop_grace_s = grace;
    return o;
  };
  {
    ResultsDir results(dir);
    const BatchResult r = run_batch(short_scenarios(), options(results, 0.0), stopping);
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.driven, 0);
    EXPECT_LE(steps.load(), 52);  // the drive ended within a cycle of the stop
    EXPECT_FALSE(results.read_record("SD", 0).has_value());
  }
  // With a grace longer than the drive, the drive in progress ends and is recorded.
  stop = false;
  ResultsDir results(dir);
  const BatchResult r = run_batch(short_scenarios(), options(results, 600.0), stopping);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.driven, 1);
  ASSERT_TRUE(results.read_record("SD", 0).has_value());
  EXPECT_GT(results.read_record("SD", 0)->memory.peak_rss_mib, 0.0);
  EXPECT_GT(results.read_record("SD", 0)->memory.rss_mib, 0.0);
}

TEST(BatchRunner, TheHeartbeatShowsTheDriveInProgress) {
  std::mutex m;
  std::condition_variable cv;
  std::vector<RunningDrive> seen;
  const ControllerFactory waiting = [&] {
    return std::make_unique<HookedController>([&](int cycle) {
      if (cycle != 100) return;
      std::unique_lock<std::mutex> lock(m);  // hold the drive at cycle 100 until a heartbeat came
      cv.wait_for(lock, std::chrono::seconds(20), [&] { return !seen.empty(); });
    });
  };
  BatchOptions o;
  o.drives = 1;
  o.base_seed = 7;
  o.heartbeat_s = 0.01;
  o.heartbeat = [&](const std::vector<RunningDrive>& running) {
    const std::lock_guard<std::mutex> lock(m);
    if (seen.empty()) seen = running;
    cv.notify_all();
  };
  const BatchResult r = run_batch(short_scenarios(), o, waiting);
  EXPECT_TRUE(r.complete);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].scenario, "SD");
  EXPECT_EQ(seen[0].seed, 7u);
  EXPECT_GE(seen[0].time, 0.0);
  EXPECT_LE(seen[0].time, 1.0 + 1e-9);  // held at cycle 100: at most 1 s simulated
  EXPECT_DOUBLE_EQ(seen[0].time_limit, short_scenarios()[0].time_limit());
}

TEST(BatchRunner, ADirectoryIsContinuedOnlyByTheSameRun) {
  const std::filesystem::path dir = fresh_dir("identity");
  ResultsDir results(dir);
  BatchOptions o;
  o.drives = 1;
  o.results = &results;
  o.resume = true;
  EXPECT_THROW(
      {
        try {
          run_batch(short_scenarios(), o, simple());
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("--resume: it holds no run to resume"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  o.resume = false;
  run_batch(short_scenarios(), o, simple());
  o.base_seed = 5;
  try {
    run_batch(short_scenarios(), o, simple());
    FAIL() << "another run was accepted in the directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds another run: base_seed is 0 there, 5 here"), std::string::npos)
        << e.what();
  }
}

TEST(BatchRunner, ASecondRunCannotUseALockedDirectory) {
  const std::filesystem::path dir = fresh_dir("lock");
  const ResultsDir first(dir);
  try {
    const ResultsDir second(dir);
    FAIL() << "two runs hold one directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another mpcb run (pid"), std::string::npos) << e.what();
  }
}

TEST(BatchRunner, AFileOrNothingIsNotAResultsDirectory) {
  const std::filesystem::path dir = fresh_dir("file");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "a_file";
  { std::ofstream(file) << "x"; }
  EXPECT_THROW(ResultsDir{file}, std::runtime_error);
  EXPECT_THROW(ResultsDir{std::filesystem::path()}, std::runtime_error);
}

TEST(BatchRunner, ADriveThatCannotBeSpawnedIsRecordedAndTheBatchGoesOn) {
  Scenario impossible = default_scenario(ScenarioKind::kAL);
  impossible.name = "AL_crowded";
  auto& al = std::get<AlSettings>(impossible.settings);
  al.target_count = {5, 5};
  al.target_rear_offset = {0.0, 20.0};
  impossible.spawn.max_attempts = 50;
  const std::filesystem::path dir = fresh_dir("spawn");
  ResultsDir results(dir);
  BatchOptions o;
  o.drives = 2;
  o.jobs = 2;
  o.results = &results;
  const BatchResult r = run_batch({impossible, default_scenario(ScenarioKind::kSD)}, o, simple());
  ASSERT_TRUE(r.complete);
  const ScenarioSummary& crowded = r.scenarios.at("AL_crowded");
  EXPECT_EQ(crowded.drives(), 2u);
  ASSERT_EQ(crowded.failures().size(), 2u);
  EXPECT_EQ(crowded.failures()[1].seed, 1u);
  EXPECT_EQ(crowded.failures()[1].reason, "spawn_error");
  EXPECT_NE(results.read_record("AL_crowded", 1)->message.find("could not place"), std::string::npos);
  EXPECT_EQ(r.scenarios.at("SD").drives(), 2u);
}

TEST(BatchRunner, ScenarioNamesMustBeSafeFileNamesAndDistinct) {
  Scenario escaping = default_scenario(ScenarioKind::kSD);
  escaping.name = "../../outside";
  BatchOptions o;
  o.drives = 0;
  EXPECT_THROW(run_batch({escaping}, o, simple()), std::invalid_argument);
  EXPECT_THROW(run_batch({default_scenario(ScenarioKind::kSD), default_scenario(ScenarioKind::kSD)}, o, simple()),
               std::invalid_argument);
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

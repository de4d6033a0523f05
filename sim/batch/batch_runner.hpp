#pragma once
/// Runs many drives of many scenarios on `jobs` threads (the calling one included) and
/// summarises them per scenario.
///
/// Drive i (0 ≤ i < drives) of a scenario uses seed base_seed + i. Shard k of n runs the
/// contiguous range of drives [⌊k·drives/n⌋, ⌊(k+1)·drives/n⌋), so the shards of a run partition
/// it and their summaries merge (`mpcb merge`) into the summary of the whole run. Every drive gets
/// a fresh controller from the factory; results are gathered in drive order, so the summary does
/// not depend on the number of threads (timings aside).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/drive/controller.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/batch/results_dir.hpp"
#include "sim/batch/scenario_summary.hpp"

namespace mpcb::sim {

struct BatchOptions {
  int drives = 100;             ///< per scenario
  std::uint64_t base_seed = 0;
  int jobs = 1;                 ///< worker threads
  int shard = 0, shards = 1;    ///< this run is shard `shard` of `shards`
  /// Where each drive's record and replay go as the drive ends (sim/batch/results_dir.hpp);
  /// drives already recorded there are not driven again. Null: nothing is written.
  ResultsDir* results = nullptr;
  /// What else makes the run, recorded in DIR/run.json beside the seeds, the shard, `save_all`
  /// and the scenarios' names and definitions (e.g. the configuration hash).
  nlohmann::json identity = nlohmann::json::object();
  /// The results directory must already hold this run (mpcb run --resume).
  bool resume = false;
  /// Which replays to write: every failure and the success with the lowest seed per scenario,
  /// or every drive.
  bool save_all = false;
  /// For every drive that failed on safety (collision, off road, solver failure): whether a
  /// safe plan existed a few seconds before, searched offline (sim/hindsight/safe_plan_check.hpp);
  /// the verdict goes into the failure's entry of the summary.
  bool check_safe_plans = true;
  /// When it becomes true (a signal handler sets it), no further drive starts; those running
  /// may go on for `stop_grace_s` of wall time to end and be recorded, then they are abandoned
  /// (not recorded: the next run of the batch drives them again).
  const std::atomic<bool>* stop = nullptr;
  double stop_grace_s = 10.0;
  /// Called every `heartbeat_s` of wall time while drives run, with the drives in progress: a
  /// progress display for drives that take minutes. Null: none.
  std::function<void(const std::vector<struct RunningDrive>&)> heartbeat;
  double heartbeat_s = 30.0;
};

/// A drive in progress, for the heartbeat.
struct RunningDrive {
  std::string scenario;
  std::uint64_t seed = 0;
  double time = 0.0;        ///< simulated time reached [s]
  double time_limit = 0.0;  ///< the scenario's [s]
  double wall_s = 0.0;      ///< wall time since the drive started [s]
};

/// What a drive ended with, for the progress display.
struct DriveEvent {
  std::string scenario;
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;
  std::string message;  ///< details of a failure (the SpawnError of a spawn_error)
  int done = 0, total = 0;  ///< drives finished so far in the whole batch (recorded ones included), and in all
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;
using ProgressCallback = std::function<void(const DriveEvent&)>;

struct BatchResult {
  std::map<std::string, ScenarioSummary> scenarios;   ///< by scenario name; empty unless complete
  std::map<std::string, std::vector<std::string>> saved;  ///< replays written, relative to the results directory
  int total = 0;      ///< drives of the batch
  int recorded = 0;   ///< of which were found already recorded in the results directory
  int driven = 0;     ///< of which were driven now
  bool complete = false;  ///< every drive is done (false: stopped early)
};

/// The drive indices [first, last) of a shard. Throws std::invalid_argument on a bad shard.
std::pair<int, int> shard_range(int drives, int shard, int shards);

/// Throws std::invalid_argument for bad options (and scenario names that are not safe file
/// names or are used twice). A std::exception the controller throws (in engage or step) is that
/// drive's "solver_failure": the drive runner catches it. A drive whose world cannot be spawned
/// (SpawnError) is recorded as a failure "spawn_error" with the error's message, and the batch
/// goes on. Any other exception of a drive (a record or replay that cannot be written, the
/// controller factory, …) ends the batch: the other workers stop after their current drive, the
/// drives recorded so far stay recorded, and run_batch rethrows the first such exception.
///
/// With a results directory, the summary is rebuilt from the records in drive order, so a run
/// continued after an interruption has the summary of an uninterrupted one (timings aside).
BatchResult run_batch(const std::vector<Scenario>& scenarios, const BatchOptions& options,
                      const ControllerFactory& make_controller, const ProgressCallback& progress = {});

/// The names of the primitives in a set summary: "{DBM, LC, CS, PV×3}" → DBM, LC, CS, PV.
std::vector<std::string> primitives_of_set(const std::string& set_summary);

}  // namespace mpcb::sim

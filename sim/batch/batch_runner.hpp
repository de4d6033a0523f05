#pragma once
/// Runs many drives of many scenarios on `jobs` threads (the calling one included) and
/// summarises them per scenario.
///
/// Drive i (0 ≤ i < drives) of a scenario uses seed base_seed + i. Shard k of n runs the
/// contiguous range of drives [⌊k·drives/n⌋, ⌊(k+1)·drives/n⌋), so the shards of a run partition
/// it and their summaries merge (`mpcb merge`) into the summary of the whole run. Every drive gets
/// a fresh controller from the factory; results are gathered in drive order, so the summary does
/// not depend on the number of threads (timings aside).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/drive/controller.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/batch/scenario_summary.hpp"

namespace mpcb::sim {

struct BatchOptions {
  int drives = 100;             ///< per scenario
  std::uint64_t base_seed = 0;
  int jobs = 1;                 ///< worker threads
  int shard = 0, shards = 1;    ///< this run is shard `shard` of `shards`
  /// Where replays go (DIR/drives/<SC>_<seed>.json); empty: none are written.
  std::filesystem::path out;
  /// Which replays to write: every failure and the success with the lowest seed per scenario,
  /// or every drive.
  bool save_all = false;
};

/// What a drive ended with, for the progress display.
struct DriveEvent {
  std::string scenario;
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;
  int done = 0, total = 0;  ///< drives finished so far in the whole batch, and in all
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;
using ProgressCallback = std::function<void(const DriveEvent&)>;

struct BatchResult {
  std::map<std::string, ScenarioSummary> scenarios;   ///< by scenario name
  std::map<std::string, std::vector<std::string>> saved;  ///< replays written, relative to out
};

/// The drive indices [first, last) of a shard. Throws std::invalid_argument on a bad shard.
std::pair<int, int> shard_range(int drives, int shard, int shards);

/// Throws std::invalid_argument for bad options. A std::exception the controller throws (in
/// engage or step) is that drive's "solver_failure": the drive runner catches it. Any other exception of a drive
/// (SpawnError, a replay that cannot be written, the controller factory, …) ends the batch: the
/// other workers stop after their current drive, nothing is summarised, and run_batch rethrows
/// the first such exception.
BatchResult run_batch(const std::vector<Scenario>& scenarios, const BatchOptions& options,
                      const ControllerFactory& make_controller, const ProgressCallback& progress = {});

/// The names of the primitives in a set summary: "{DBM, LC, CS, PV×3}" → DBM, LC, CS, PV.
std::vector<std::string> primitives_of_set(const std::string& set_summary);

}  // namespace mpcb::sim

#pragma once
/// The results directory of one run (docs/results-format.md):
///
///   DIR/.lock                      held (flock) while a run writes DIR: one run at a time
///   DIR/run.json                   what the run is; only the same run continues in DIR
///   DIR/records/<SC>_<seed>.json   one per finished drive, written as the drive ends
///   DIR/drives/<SC>_<seed>.json    replays
///   DIR/summary.json               rebuilt from the records once every drive is done
///
/// Every file is written atomically (sim/batch/atomic_file.hpp), so a run killed at any moment
/// leaves each finished drive's record whole, and running it again drives only the rest.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "sim/batch/process_memory.hpp"
#include "sim/batch/scenario_summary.hpp"

namespace mpcb::sim {

/// What one finished drive left: its outcome and its contribution to the scenario's summary.
struct DriveRecord {
  std::string scenario;
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;   ///< "" on success; "spawn_error" for a drive that could not be set up
  std::string message;  ///< details of a failure
  std::string replay;   ///< the replay written when the drive ended, relative to DIR ("" none)
  ScenarioSummary summary;  ///< of this drive alone
  /// The process's resident memory as the drive ended (with --jobs > 1, of all drives running);
  /// machine facts like timings, not compared between runs.
  ProcessMemory memory;
};

class ResultsDir {
 public:
  /// Creates `dir` if needed and locks it. Throws std::runtime_error naming the directory when it
  /// cannot be used: empty name, not a directory, not writable, or in use by another run.
  explicit ResultsDir(const std::filesystem::path& dir);
  ~ResultsDir();
  ResultsDir(const ResultsDir&) = delete;
  ResultsDir& operator=(const ResultsDir&) = delete;

  /// Binds the directory to the run `identity` (a JSON object of what makes the run: seeds,
  /// scenario definitions, configuration, …). A directory without results takes it; one holding
  /// the same run is continued (returns true); one holding another run, or results without
  /// run.json, is refused, naming the key that differs. `must_continue`: refuse a directory that
  /// does not hold this run yet (mpcb run --resume).
  bool bind(const nlohmann::json& identity, bool must_continue);

  const std::filesystem::path& path() const { return dir_; }
  /// The record of a drive, if it finished. Throws std::runtime_error naming the file when the
  /// record is not a record of that drive.
  std::optional<DriveRecord> read_record(const std::string& scenario, std::uint64_t seed) const;
  void write_record(const DriveRecord& record) const;
  /// The record of drive `seed` of `scenario` in `text`; throws std::invalid_argument saying
  /// what is wrong unless it is one.
  static DriveRecord parse_record(const std::string& text, const std::string& scenario, std::uint64_t seed);
  /// Writes DIR/`relative` atomically (creating its folder); errors name the path.
  void write(const std::string& relative, std::string_view bytes) const;
  /// Removes DIR/`relative` if it is there.
  void remove(const std::string& relative) const;

  static std::string replay_name(const std::string& scenario, std::uint64_t seed);

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

}  // namespace mpcb::sim

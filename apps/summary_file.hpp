#pragma once
// summary.json of a run (docs/results-format.md): per-scenario summaries with the histograms that
// let shards merge, plus what the run was.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_io/strict_yaml.hpp"
#include "sim/batch/scenario_summary.hpp"

namespace mpcb::apps {

struct RunSummary {
  std::string machine;
  std::uint64_t base_seed = 0;
  int drives_per_scenario = 0;
  std::vector<std::string> shards;  ///< "i/n" of every shard merged in
  std::map<std::string, sim::ScenarioSummary> scenarios;
  std::map<std::string, std::vector<std::string>> saved_drives;
  /// Run with --save-all: every drive's replay is saved (else failures and the lowest-seed
  /// success per scenario).
  bool save_all = false;
  /// The effective configuration, every value, as an object mirroring the YAML file (null when a
  /// summary written before it was recorded is read), and its hash (config_io::configuration_hash;
  /// empty: not recorded).
  nlohmann::json configuration;
  std::string configuration_hash;
  /// Per scenario, the hash of its definition (sim::Scenario::definition_hash; absent in
  /// summaries written before it was recorded).
  std::map<std::string, std::string> scenario_definitions;
};

/// Records `entries` (sim::configuration_entries) as the summary's configuration and its hash.
void set_configuration(RunSummary& summary, const std::vector<config_io::Entry>& entries);

/// A line naming this machine: host name and core count.
std::string machine_description();
/// Writes DIR/summary.json atomically; throws std::runtime_error naming the path on failure.
void write_summary(const RunSummary& summary, const std::filesystem::path& dir);
/// Throws std::invalid_argument naming the file and what is wrong, also for a scenario name that
/// is not a safe file name or a saved drive that is not DIR/drives/<scenario>_<seed>.json.
RunSummary read_summary(const std::filesystem::path& dir);
/// read_summary of the text of a summary.json; `path` names it in errors.
RunSummary parse_summary(const std::string& text, const std::string& path);
/// The Table II analogue and the timings, as text.
std::string table(const RunSummary& summary);

}  // namespace mpcb::apps

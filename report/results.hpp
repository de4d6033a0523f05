#pragma once
/// Reading a results DIR (docs/results-format.md): summary.json and the replay logs in drives/.
///
/// Every reader validates what it reads and throws `ResultsError` naming the file and the field
/// ("DIR/summary.json: scenarios.AL.failures[0].seed: expected an integer, got a string"), so a
/// malformed run is reported where it is malformed, not as a blank page in the browser.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpcb::report {

/// A results DIR that is missing, unreadable or not in the documented format.
class ResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One failure of Table II: the seed of the drive and why it failed ("collision:vehicle/3").
struct Failure {
  long long seed = 0;
  std::string reason;
};

/// What the report needs of one scenario of summary.json (the JSON itself is kept as well).
struct ScenarioSummary {
  std::string name;  ///< "AL", "OA", "TI", "SD" or whatever the run used
  long long drives = 0;
  long long successes = 0;
  double success_rate = 0.0;
  std::vector<Failure> failures;
  std::vector<std::string> saved_drives;  ///< paths relative to the results DIR
  /// Cycles on the minimal-risk fallback by seed (fallback.per_drive; drives with none are not
  /// listed); false in summaries that do not record them.
  bool fallback_recorded = false;
  std::map<long long, long long> fallback_cycles;
};

/// summary.json, validated.
struct Summary {
  nlohmann::json json;                     ///< the whole document, as read
  std::vector<ScenarioSummary> scenarios;  ///< in the document's key order
  /// The hash of the run's effective configuration (`json["configuration"]`); empty in summaries
  /// written before the configuration was recorded.
  std::string configuration_hash;
  /// The run's first seed and its drives per scenario (base_seed, drives_per_scenario); −1 where
  /// the summary does not record them.
  long long base_seed = -1, drives_per_scenario = -1;
};

/// Dotted keys whose values differ between two recorded configurations (objects mirroring the
/// YAML file; a key present in one only counts), in byte order. Not an object: no keys.
std::vector<std::string> configuration_differences(const nlohmann::json& a, const nlohmann::json& b);
/// The value at a dotted key of a configuration object (null when absent).
nlohmann::json configuration_value(const nlohmann::json& configuration, const std::string& key);

/// Reads and validates DIR/summary.json.
Summary load_summary(const std::filesystem::path& results_dir);

/// Reads and validates one replay log (drives/<SC>_<seed>.json). `display_name` is how the file
/// is named in error messages.
nlohmann::json load_drive(const std::filesystem::path& file, const std::string& display_name);

/// A drive chosen for the replay: its id "<SC>_<seed>" and its file.
struct DriveRef {
  std::string id;
  std::string scenario;
  long long seed = 0;
  std::filesystem::path file;  ///< relative to the results DIR
};

/// The default choice (issue 6): per scenario, the first saved drive that is not a failure, and
/// every saved failure (at most `max_failures` of them per scenario when that is positive).
std::vector<DriveRef> default_drives(const Summary& summary, int max_failures = 0);

/// Drives named on the command line ("AL_0", "TI_12"); each must exist in DIR/drives/.
std::vector<DriveRef> named_drives(const std::filesystem::path& results_dir,
                                   const std::vector<std::string>& ids);

/// Parses "<SC>_<seed>" (also "drives/<SC>_<seed>.json"); false when it does not match.
bool parse_drive_id(const std::string& text, std::string& scenario, long long& seed);

}  // namespace mpcb::report

#pragma once
/// The report of a run: one self-contained HTML file (Table II analogue, computation time against
/// state dimension, and a replay viewer of chosen drives) made from a results DIR
/// (docs/results-format.md). The page needs no network: the plotting library and the viewer are
/// inlined, the data embedded as JSON. See docs/report.md.

#include <filesystem>
#include <string>
#include <vector>

#include "report/results.hpp"

namespace mpcb::report {

struct ReportOptions {
  /// Drives to replay, as "<SC>_<seed>" ("AL_0", "TI_12"). Empty: per scenario a success and each
  /// saved failure (see default_drives).
  std::vector<std::string> drives;
  /// With the default choice, at most this many failures per scenario (0: all of them).
  int max_failures = 0;
  /// Folder with template.html, viewer.js, style.css and node_modules/ (after `npm ci`). Empty:
  /// the environment variable MPCB_REPORT_WEB_DIR, else report/web/ of the source tree.
  std::filesystem::path web_dir;
  /// Shown as the page's title and heading.
  std::string title = "mpc-builder report";
  /// A second results DIR (same scenarios and seeds, another configuration) whose success rates
  /// form a row of their own above the run's in the table "Success rate by set-up"; the keys in
  /// which the two configurations differ are listed below it. Empty: the run's row only.
  std::filesystem::path baseline;
  /// The baseline's row label. Empty: "paper's set-up (gap acceptance off)" when the baseline's
  /// configuration has gap_acceptance.enabled = false, else "baseline".
  std::string baseline_label;
  /// The run's row label.
  std::string label = "ours";
};

/// What write_report wrote.
struct ReportInfo {
  std::filesystem::path html;
  std::vector<std::string> drive_ids;  ///< the drives embedded for the replay
  std::uintmax_t bytes = 0;
  std::string configuration_hash;           ///< of the run (empty: not recorded)
  std::string baseline_label;               ///< empty without a baseline
  std::string baseline_configuration_hash;
};

/// Reads DIR/summary.json and the chosen drive logs, validates them (ResultsError names the file
/// and the field), and writes the report to `out_html` (folders created as needed).
/// Throws ResultsError for a bad results DIR and std::runtime_error when the front-end files are
/// missing (with the command that installs them).
ReportInfo write_report(const std::filesystem::path& results_dir, const std::filesystem::path& out_html,
                        const ReportOptions& options = {});

/// The folder write_report takes its front-end files from, given the options.
std::filesystem::path resolve_web_dir(const ReportOptions& options);

}  // namespace mpcb::report

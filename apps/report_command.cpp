#include "apps/commands.hpp"

#include <iostream>
#include <memory>

#include "report/report.hpp"

namespace mpcb::apps {

void add_report_command(CLI::App& app) {
  struct Args {
    std::string dir;
    std::string out;
    std::vector<std::string> drives;
    int max_failures = 0;
    std::string title = "mpc-builder report";
    std::string baseline;
    std::string baseline_label;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("report", "Write the HTML report (tables, timing figure, replays) of a results DIR");
  cmd->add_option("DIR", args->dir, "Results DIR written by `mpcb run --out DIR`")->required();
  cmd->add_option("--out,-o", args->out, "HTML file to write (default: DIR/report.html)");
  cmd->add_option("--drives", args->drives, "Drives to replay, e.g. AL_0,TI_12 (default: a success and each failure per scenario)")
      ->delimiter(',');
  cmd->add_option("--max-failures", args->max_failures, "With the default choice: at most N failures per scenario (0: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--title", args->title, "Title of the page");
  cmd->add_option("--baseline", args->baseline,
                  "Second results DIR (e.g. the paper's set-up: mpcb run --set gap_acceptance.enabled=false): "
                  "its success rates as a row above the run's");
  cmd->add_option("--baseline-label", args->baseline_label,
                  "Row label of --baseline (default: \"paper's set-up (gap acceptance off)\" when its configuration "
                  "has gap acceptance off, else \"baseline\")");
  cmd->callback([args] {
    mpcb::report::ReportOptions options;
    options.drives = args->drives;
    options.max_failures = args->max_failures;
    options.title = args->title;
    options.baseline = args->baseline;
    options.baseline_label = args->baseline_label;
    const std::filesystem::path out =
        args->out.empty() ? std::filesystem::path(args->dir) / "report.html" : std::filesystem::path(args->out);
    try {
      const auto info = mpcb::report::write_report(args->dir, out, options);
      std::cout << "report: wrote " << info.html.string() << " (" << (info.bytes + 512) / 1024 << " KiB, "
                << info.drive_ids.size() << " replays)\n";
      const auto hash = [](const std::string& h) { return h.empty() ? std::string("not recorded") : h; };
      std::cout << "report: configuration " << hash(info.configuration_hash) << "\n";
      if (!info.baseline_label.empty()) {
        std::cout << "report: baseline '" << info.baseline_label << "' from " << args->baseline << ", configuration "
                  << hash(info.baseline_configuration_hash) << "\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "mpcb report: error: " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace mpcb::apps

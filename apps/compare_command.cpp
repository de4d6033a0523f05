// mpcb compare A B: two runs of the same drives, drive by drive (docs/report.md, "Comparing two runs").
#include <iostream>
#include <memory>

#include "apps/commands.hpp"
#include "report/comparison.hpp"

namespace mpcb::apps {

void add_compare_command(CLI::App& app) {
  struct Args {
    std::string a, b;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two results DIRs drive by drive: rates with 95 % intervals, the drives that changed, McNemar's test");
  cmd->add_option("A", args->a, "Results DIR of the run before (mpcb run --out A)")->required();
  cmd->add_option("B", args->b, "Results DIR of the run after, on the same seeds")->required();
  cmd->add_flag("--json", args->json, "Print the comparison as JSON instead of the table");
  cmd->callback([args] {
    try {
      const report::Summary a = report::load_summary(args->a);  // A first: its error is the one shown
      const report::Comparison c = report::compare_runs(a, report::load_summary(args->b));
      if (args->json) {
        std::cout << report::comparison_json(c).dump(2) << "\n";
      } else {
        std::cout << report::comparison_table(c, args->a, args->b);
      }
    } catch (const std::exception& e) {
      std::cerr << "mpcb compare: error: " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace mpcb::apps

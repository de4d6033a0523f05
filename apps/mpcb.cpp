// mpcb: the command line of mpc-builder.
#include <iostream>

#include "apps/commands.hpp"

namespace mpcb::apps {
namespace {
int g_exit_code = 0;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace mpcb::apps

int main(int argc, char** argv) {
  CLI::App app{"mpcb: compose nonlinear MPC problems from primitives and solve them in real time"};
  app.require_subcommand(1);
  mpcb::apps::add_run_command(app);
  mpcb::apps::add_merge_command(app);
  mpcb::apps::add_compare_command(app);
  mpcb::apps::add_compose_command(app);
  mpcb::apps::add_verify_command(app);
  mpcb::apps::add_bench_command(app);
  mpcb::apps::add_report_command(app);
  mpcb::apps::add_commonroad_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "mpcb: " << e.what() << "\n";
    return 1;
  }
  return mpcb::apps::exit_code();
}

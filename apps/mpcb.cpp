// mpcb: the command line of mpc-builder.
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/report_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mpcb: compose nonlinear MPC problems from primitives and solve them in real time"};
  app.require_subcommand(0, 1);
  add_report_command(app);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) std::cout << app.help();
  return 0;
}

// mpcb: the command line of mpc-builder.
#include <CLI/CLI.hpp>
#include <iostream>

void add_verify_command(CLI::App& app);
void add_bench_command(CLI::App& app);

int main(int argc, char** argv) {
  CLI::App app{"mpcb: compose nonlinear MPC problems from primitives and solve them in real time"};
  app.require_subcommand(0, 1);
  add_verify_command(app);
  add_bench_command(app);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) std::cout << app.help();
  return 0;
}

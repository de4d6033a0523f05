// `mpcb bench`: placeholder, filled below.
#include <CLI/CLI.hpp>
void add_bench_command(CLI::App&) {}

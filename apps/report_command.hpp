#pragma once
#include <CLI/CLI.hpp>

/// `mpcb report DIR [--out FILE] [--drives SC_seed,...] [--max-failures N]`: the HTML report of a
/// results DIR (docs/report.md).
void add_report_command(CLI::App& app);

#pragma once
// Each subcommand of mpcb lives in its own file and registers itself with add_<name>_command.
// A subcommand's callback runs the command and records its exit code with set_exit_code;
// errors are exceptions, printed by main.
#include <CLI/CLI.hpp>

namespace mpcb::apps {
void set_exit_code(int code);
int exit_code();

void add_compose_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_bench_command(CLI::App& app);
/// `mpcb report DIR [--out FILE] [--drives SC_seed,...] [--max-failures N]` (docs/report.md).
void add_report_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_merge_command(CLI::App& app);
/// `mpcb compare A B [--json]` (docs/report.md, "Comparing two runs").
void add_compare_command(CLI::App& app);
/// `mpcb commonroad FILE.xml... [--out DIR] [--replace-obstacles]` (docs/commonroad.md).
void add_commonroad_command(CLI::App& app);

/// "first..last" of the drives of a shard.
std::string shard_range_text(int drives, int shard, int shards);
/// The shard "i/n" as {i, n}; throws std::invalid_argument naming `what` unless 0 ≤ i < n.
std::pair<int, int> parse_shard(const std::string& text, const std::string& what = "--shard");
}  // namespace mpcb::apps

// mpcb run: drive the scenarios with the MPC Builder and summarise the runs (Table II analogue).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "apps/commands.hpp"
#include "apps/summary_file.hpp"
#include "sim/batch/batch_runner.hpp"
#include "sim/batch/configuration.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "sim/scenario/scenario_parser.hpp"

namespace mpcb::apps {

namespace {

struct RunOptions {
  std::string scenario = "all";
  std::vector<std::string> scenario_files;
  int drives = 100;
  std::uint64_t seed = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "results";
  std::string shard = "0/1";
  std::string config;
  std::vector<std::string> sets;
  bool save_all = false;
};

std::vector<sim::Scenario> scenarios_of(const RunOptions& o) {
  std::vector<sim::Scenario> list;
  for (const std::string& file : o.scenario_files) list.push_back(sim::load_scenario(file));
  if (!list.empty()) return list;
  const sim::ScenarioKind kinds[] = {sim::ScenarioKind::kAL, sim::ScenarioKind::kOA, sim::ScenarioKind::kTI,
                                     sim::ScenarioKind::kSD};
  for (sim::ScenarioKind k : kinds) {
    if (o.scenario == "all" || o.scenario == sim::to_string(k)) list.push_back(sim::default_scenario(k));
  }
  if (list.empty()) {
    throw std::invalid_argument("--scenario '" + o.scenario + "' is none of AL, OA, TI, SD, all");
  }
  return list;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1, n = -1;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2) {
    throw std::invalid_argument("--shard '" + text + "' is not of the form i/n");
  }
  sim::shard_range(0, i, n);  // validates
  return {i, n};
}

int run(const RunOptions& o) {
  const std::vector<sim::Scenario> scenarios = scenarios_of(o);
  const auto [shard, shards] = parse_shard(o.shard);
  const sim::MpcControllerSettings settings = sim::load_configuration(o.config, o.sets);

  sim::BatchOptions b;
  b.drives = o.drives;
  b.base_seed = o.seed;
  b.jobs = o.jobs;
  b.shard = shard;
  b.shards = shards;
  b.out = o.out;
  b.save_all = o.save_all;
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto progress = [tty](const sim::DriveEvent& e) {
    if (!e.success) {
      std::cerr << (tty ? "\r" : "") << "  " << e.scenario << " seed " << e.seed << ": " << e.reason
                << "                    \n";
    }
    if (tty || e.done == e.total || e.done % 10 == 0) {
      std::cerr << (tty ? "\r" : "") << "[" << e.done << "/" << e.total << "] drives done" << (tty ? "" : "\n")
                << std::flush;
    }
  };
  std::cerr << "mpcb run: " << scenarios.size() << " scenario(s), drives " << shard_range_text(o.drives, shard, shards)
            << " of " << o.drives << " each, seed " << o.seed << ", " << o.jobs << " job(s)\n";
  RunSummary s;
  set_configuration(s, sim::configuration_entries(settings));
  std::cerr << "  configuration " << settings.builder.primitives.source;
  for (const std::string& a : o.sets) std::cerr << ", --set " << a;
  std::cerr << " (hash " << s.configuration_hash << ")\n";
  const sim::BatchResult r = sim::run_batch(
      scenarios, b,
      [&settings] { return std::make_unique<sim::MpcController>(settings); }, progress);
  if (tty) std::cerr << "\n";

  s.machine = machine_description();
  s.base_seed = o.seed;
  s.drives_per_scenario = o.drives;
  s.shards = {o.shard};
  s.scenarios = r.scenarios;
  s.saved_drives = r.saved;
  write_summary(s, o.out);
  std::cout << table(s) << "wrote " << o.out << "/summary.json\n";
  return 0;
}

}  // namespace

std::string shard_range_text(int drives, int shard, int shards) {
  const auto [first, last] = sim::shard_range(drives, shard, shards);
  return std::to_string(first) + ".." + std::to_string(last - 1);
}

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Drive the scenarios with the MPC Builder and write DIR/summary.json");
  CLI::Option* scenario = cmd->add_option("--scenario", o->scenario, "AL, OA, TI, SD or all")->capture_default_str();
  cmd->add_option("--scenario-file", o->scenario_files, "scenario files to run instead (scenarios/*.yaml format)")
      ->excludes(scenario);
  cmd->add_option("--drives", o->drives, "drives per scenario")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "base seed: drive i uses seed + i")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads (1 to 256)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--out", o->out, "results directory")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run shard i of n of the drives (merge shards with mpcb merge)")->capture_default_str();
  cmd->add_option("--config", o->config, "configuration file (default: the built-in values, = config/default.yaml)");
  cmd->add_option("--set", o->sets, "KEY=VALUE: override one value of the configuration (dotted key, repeatable), "
                                    "e.g. --set gap_acceptance.enabled=false")
      ->allow_extra_args(false);
  cmd->add_flag("--save-all", o->save_all, "write the replay of every drive (default: failures and one success)");
  cmd->callback([o] { set_exit_code(run(*o)); });
}

}  // namespace mpcb::apps

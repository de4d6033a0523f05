// mpcb run: drive the scenarios with the MPC Builder and summarise the runs (Table II analogue).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "apps/commands.hpp"
#include "apps/stop_signal.hpp"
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
  bool resume = false;
  bool no_safe_plan_check = false;
};

std::vector<sim::Scenario> scenarios_of(const RunOptions& o) {
  std::vector<sim::Scenario> list;
  for (const std::string& file : o.scenario_files) list.push_back(sim::load_scenario(file));
  if (!list.empty()) return list;
  const sim::ScenarioKind kinds[] = {sim::ScenarioKind::kAL, sim::ScenarioKind::kOA, sim::ScenarioKind::kTI,
                                     sim::ScenarioKind::kSD};
  for (sim::ScenarioKind k : kinds) {
    if (o.scenario == "all" || o.scenario == sim::to_string(k)) list.push_back(sim::builtin_scenario(k));
  }
  if (list.empty()) {
    throw std::invalid_argument("--scenario '" + o.scenario + "' is none of AL, OA, TI, SD, all");
  }
  return list;
}

int run(const RunOptions& o) {
  const std::vector<sim::Scenario> scenarios = scenarios_of(o);
  const auto [shard, shards] = parse_shard(o.shard);
  const sim::MpcControllerSettings settings = sim::load_configuration(o.config, o.sets);
  // Checked and locked before the first drive: a directory that cannot take the results, or
  // that another run is writing, is refused now, not after hours of driving.
  sim::ResultsDir dir(o.out);

  RunSummary s;
  set_configuration(s, sim::configuration_entries(settings));
  sim::BatchOptions b;
  b.drives = o.drives;
  b.base_seed = o.seed;
  b.jobs = o.jobs;
  b.shard = shard;
  b.shards = shards;
  b.results = &dir;
  b.identity = {{"configuration_hash", s.configuration_hash}};
  b.resume = o.resume;
  b.save_all = o.save_all;
  b.check_safe_plans = !o.no_safe_plan_check;
  b.stop = &stop_on_signals();
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto progress = [tty](const sim::DriveEvent& e) {
    if (!e.success) {
      std::cerr << (tty ? "\r" : "") << "  " << e.scenario << " seed " << e.seed << ": " << e.reason
                << (e.reason == "spawn_error" ? " (" + e.message + ")" : std::string()) << "                    \n";
    }
    if (tty || e.done == e.total || e.done % 10 == 0) {
      std::cerr << (tty ? "\r" : "") << "[" << e.done << "/" << e.total << "] drives done" << (tty ? "" : "\n")
                << std::flush;
    }
  };
  // Drives that take minutes (long time limits) say where they are every half minute.
  b.heartbeat_s = 30.0;
  b.heartbeat = [tty](const std::vector<sim::RunningDrive>& running) {
    std::string line;
    for (const sim::RunningDrive& d : running) {
      if (d.wall_s < 30.0) continue;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s seed %llu at %.0f s of %.0f s (%.0f s running)", line.empty() ? "" : ", ",
                    d.scenario.c_str(), static_cast<unsigned long long>(d.seed), d.time, d.time_limit, d.wall_s);
      line += buf;
    }
    if (!line.empty()) std::cerr << (tty ? "\r" : "") << "  in progress: " << line << "\n" << std::flush;
  };
  std::cerr << "mpcb run: " << scenarios.size() << " scenario(s), drives " << shard_range_text(o.drives, shard, shards)
            << " of " << o.drives << " each, seed " << o.seed << ", " << o.jobs << " job(s)\n";
  std::cerr << "  configuration " << settings.builder.primitives.source;
  for (const std::string& a : o.sets) std::cerr << ", --set " << a;
  std::cerr << " (hash " << s.configuration_hash << ")\n";
  const sim::BatchResult r = sim::run_batch(
      scenarios, b,
      [&settings] { return std::make_unique<sim::MpcController>(settings); }, progress);
  if (tty) std::cerr << "\n";
  if (r.recorded > 0) {
    std::cerr << "  " << r.recorded << " of " << r.total << " drives were recorded in " << o.out
              << " by an earlier run of this command and were not driven again\n";
  }
  if (!r.complete) {
    const int done = r.recorded + r.driven;
    std::cerr << "mpcb run: stopped; " << done << " of " << r.total << " drives are kept in " << o.out
              << "/records; run the same command again (or add --resume) to drive the other " << r.total - done
              << "\n";
    return 128 + (stop_signal() != 0 ? stop_signal() : 2);
  }

  s.machine = machine_description();
  s.base_seed = o.seed;
  s.drives_per_scenario = o.drives;
  s.shards = {o.shard};
  s.scenarios = r.scenarios;
  s.saved_drives = r.saved;
  s.save_all = o.save_all;
  for (const sim::Scenario& sc : scenarios) s.scenario_definitions[sc.name] = sc.definition_hash;
  write_summary(s, o.out);
  std::cout << table(s) << "wrote " << o.out << "/summary.json\n";
  return 0;
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text, const std::string& what) {
  int i = -1, n = -1;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || i < 0 || i >= n) {
    throw std::invalid_argument(what + " '" + text + "' is not of the form i/n with 0 <= i < n");
  }
  return {i, n};
}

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
  cmd->add_option("--drives", o->drives, "drives per scenario (0 to 1000000)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--seed", o->seed, "base seed: drive i uses seed + i")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads (1 to 256)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--out", o->out, "results directory")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run shard i of n of the drives (merge shards with mpcb merge)")->capture_default_str();
  cmd->add_option("--config", o->config, "configuration file (default: the built-in values, = config/default.yaml)");
  cmd->add_option("--set", o->sets, "KEY=VALUE: override one value of the configuration (dotted key, repeatable), "
                                    "e.g. --set gap_acceptance.enabled=false")
      ->allow_extra_args(false);
  cmd->add_flag("--save-all", o->save_all, "write the replay of every drive (default: failures and one success)");
  cmd->add_flag("--no-safe-plan-check", o->no_safe_plan_check,
                "skip the offline search, for each drive that failed on safety, for a safe plan from 3 s "
                "before the failure, and for each timeout, for a plan that completes the task from 8 s "
                "before the limit (sim/hindsight/safe_plan_check.hpp; a few seconds per failure)");
  cmd->add_flag("--resume", o->resume,
                "continue the run in --out (drive only what is not recorded there); refused unless --out holds "
                "this very run. Running the same command again does the same");
  cmd->callback([o] { set_exit_code(run(*o)); });
}

}  // namespace mpcb::apps

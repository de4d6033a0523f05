// mpcb merge OUT DIR...: merge the results of shards of one run into the results of the whole.
#include <iostream>

#include "apps/commands.hpp"
#include "apps/summary_file.hpp"
#include "config_io/text_file.hpp"
#include "report/results.hpp"
#include "sim/batch/batch_runner.hpp"
#include "sim/batch/results_dir.hpp"

namespace mpcb::apps {

namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> dirs;
  bool partial = false;
};

std::string or_not_recorded(const std::string& s) { return s.empty() ? std::string("(not recorded)") : s; }

std::string names_of(const std::map<std::string, sim::ScenarioSummary>& scenarios) {
  std::string list;
  for (const auto& [name, unused] : scenarios) list += (list.empty() ? "" : ", ") + name;
  return list;
}

/// Refuses `s` (read from `dir`) unless it is a shard of the same run as `all` (from `first`).
void check_same_run(const RunSummary& all, const std::string& first, const RunSummary& s, const std::string& dir) {
  const auto refuse = [&](const std::string& what, const std::string& detail = "") {
    throw std::invalid_argument(dir + ": " + what + " of " + first + detail + "; these are not shards of one run");
  };
  if (s.base_seed != all.base_seed) {
    refuse("base seed " + std::to_string(s.base_seed) + " differs from " + std::to_string(all.base_seed));
  }
  if (s.drives_per_scenario != all.drives_per_scenario) {
    refuse("drives per scenario " + std::to_string(s.drives_per_scenario) + " differ from " +
           std::to_string(all.drives_per_scenario));
  }
  if (s.configuration_hash != all.configuration_hash) {
    std::string keys;
    for (const std::string& k : report::configuration_differences(all.configuration, s.configuration)) {
      keys += (keys.empty() ? "" : ", ") + k;
    }
    refuse("configuration hash " + or_not_recorded(s.configuration_hash) + " differs from " +
               or_not_recorded(all.configuration_hash),
           keys.empty() ? std::string() : " (differing keys: " + keys + ")");
  }
  if (s.save_all != all.save_all) {
    refuse(std::string("--save-all ") + (s.save_all ? "on" : "off") + " differs from " + (all.save_all ? "on" : "off"));
  }
  if (names_of(s.scenarios) != names_of(all.scenarios)) {
    refuse("scenarios " + names_of(s.scenarios) + " differ from " + names_of(all.scenarios));
  }
  for (const auto& entry : s.scenarios) {
    const std::string& name = entry.first;  // captured below: not a structured binding (clang 14)
    const auto definition = [&](const RunSummary& r) {
      const auto it = r.scenario_definitions.find(name);
      return it == r.scenario_definitions.end() ? std::string() : it->second;
    };
    if (definition(s) != definition(all)) {
      refuse("scenario " + name + " has definition " + or_not_recorded(definition(s)) + ", not " +
             or_not_recorded(definition(all)) + " (another scenario file under the same name)");
    }
  }
}

/// The drives [first, last) each shard covers, with where it came from.
struct Covered {
  int first = 0, last = 0;
  std::string shard, dir;
};

std::string shard_range_text_of(const Covered& c) { return std::to_string(c.first) + ".." + std::to_string(c.last - 1); }

/// Refuses overlapping shards, and (unless `partial`) drives that no shard covers.
void check_coverage(std::vector<Covered> covered, int drives, bool partial) {
  std::sort(covered.begin(), covered.end(), [](const Covered& a, const Covered& b) { return a.first < b.first; });
  int reached = 0;
  const Covered* previous = nullptr;
  for (const Covered& c : covered) {
    if (c.first == c.last) continue;  // a shard with no drives
    if (previous && c.first < previous->last) {
      throw std::invalid_argument(c.dir + ": shard " + c.shard + " (drives " + shard_range_text_of(c) +
                                  ") overlaps shard " + previous->shard + " (drives " + shard_range_text_of(*previous) +
                                  ") of " + previous->dir + "; its drives would be counted twice");
    }
    if (c.first > reached && !partial) {
      throw std::invalid_argument("drives " + std::to_string(reached) + ".." + std::to_string(c.first - 1) + " of 0.." +
                                  std::to_string(drives - 1) +
                                  " are in no shard given (a shard is missing; --partial merges anyway)");
    }
    reached = c.last;
    previous = &c;
  }
  if (reached < drives && !partial) {
    throw std::invalid_argument("drives " + std::to_string(reached) + ".." + std::to_string(drives - 1) + " of 0.." +
                                std::to_string(drives - 1) +
                                " are in no shard given (a shard is missing; --partial merges anyway)");
  }
}

int merge(const MergeOptions& o) {
  RunSummary all;
  std::vector<Covered> covered;
  for (std::size_t d = 0; d < o.dirs.size(); ++d) {
    const std::string& dir = o.dirs[d];
    const RunSummary s = read_summary(dir);
    if (d == 0) {
      all.machine = s.machine;
      all.base_seed = s.base_seed;
      all.drives_per_scenario = s.drives_per_scenario;
      all.configuration = s.configuration;
      all.configuration_hash = s.configuration_hash;
      all.scenario_definitions = s.scenario_definitions;
      all.save_all = s.save_all;
      for (const auto& [name, unused] : s.scenarios) all.scenarios[name];
    } else {
      check_same_run(all, o.dirs.front(), s, dir);
    }
    for (const std::string& shard : s.shards) {
      const auto [i, n] = parse_shard(shard, dir + "/summary.json: shard");
      const auto [first, last] = sim::shard_range(s.drives_per_scenario, i, n);
      covered.push_back({first, last, shard, dir});
      all.shards.push_back(shard);
    }
    if (s.machine != all.machine && all.machine.find(s.machine) == std::string::npos) {
      all.machine += "; " + s.machine;
    }
    for (const auto& [name, summary] : s.scenarios) all.scenarios[name].merge(summary);
  }
  check_coverage(covered, all.drives_per_scenario, o.partial);

  // One run keeps the replays of every failure and of its lowest-seed success per scenario
  // (every drive with --save-all): so does the merge of its shards, each of which kept its own.
  const auto seed_of = [](const std::string& f) {  // read_summary checked f is drives/<SC>_<seed>.json
    return static_cast<std::uint64_t>(std::stoull(f.substr(f.rfind('_') + 1)));
  };
  const auto failed = [&](const std::string& name, std::uint64_t seed) {
    for (const sim::DriveFailure& x : all.scenarios[name].failures()) {
      if (x.seed == seed) return true;
    }
    return false;
  };
  std::map<std::string, std::uint64_t> first_success;
  for (const std::string& dir : o.dirs) {
    for (const auto& [name, files] : read_summary(dir).saved_drives) {
      for (const std::string& f : files) {
        if (failed(name, seed_of(f))) continue;
        const auto [it, fresh] = first_success.emplace(name, seed_of(f));
        if (!fresh) it->second = std::min(it->second, seed_of(f));
      }
    }
  }

  // Only now, with every check passed, is OUT written (and locked against a run writing it).
  const sim::ResultsDir out(o.out);
  for (const std::string& dir : o.dirs) {
    for (const auto& [name, files] : read_summary(dir).saved_drives) {
      for (const std::string& f : files) {
        const std::uint64_t seed = seed_of(f);
        if (!all.save_all && !failed(name, seed) && seed != first_success[name]) continue;
        if (!std::filesystem::equivalent(std::filesystem::path(dir), std::filesystem::path(o.out))) {
          out.write(f, config_io::read_text_file((std::filesystem::path(dir) / f).string()));
        }
        all.saved_drives[name].push_back(f);
      }
    }
  }
  for (auto& [name, files] : all.saved_drives) std::sort(files.begin(), files.end());
  write_summary(all, o.out);
  std::cout << table(all) << "wrote " << o.out << "/summary.json\n";
  return 0;
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand("merge", "Merge the results of shards (mpcb run --shard i/n) into one");
  cmd->add_option("out", o->out, "results directory to write")->required();
  cmd->add_option("dirs", o->dirs, "results directories of the shards")->required();
  cmd->add_flag("--partial", o->partial, "merge even when shards are missing (overlapping shards are still refused)");
  cmd->callback([o] { set_exit_code(merge(*o)); });
}

}  // namespace mpcb::apps

// mpcb merge OUT DIR...: merge the results of shards of one run into the results of the whole.
#include <iostream>

#include "apps/commands.hpp"
#include "apps/summary_file.hpp"
#include "report/results.hpp"

namespace mpcb::apps {

namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> dirs;
};

int merge(const MergeOptions& o) {
  RunSummary all;
  bool first = true;
  for (const std::string& dir : o.dirs) {
    const RunSummary s = read_summary(dir);
    if (first) {
      all.machine = s.machine;
      all.base_seed = s.base_seed;
      all.drives_per_scenario = s.drives_per_scenario;
      all.configuration = s.configuration;
      all.configuration_hash = s.configuration_hash;
      first = false;
    } else if (s.base_seed != all.base_seed || s.drives_per_scenario != all.drives_per_scenario) {
      throw std::invalid_argument(dir + ": base seed or drives per scenario differ from " + o.dirs.front() +
                                  "; these are not shards of one run");
    } else if (s.configuration_hash != all.configuration_hash) {
      const auto text = [](const std::string& h) { return h.empty() ? std::string("(not recorded)") : h; };
      std::string keys;
      for (const std::string& k : report::configuration_differences(all.configuration, s.configuration)) {
        keys += (keys.empty() ? "" : ", ") + k;
      }
      throw std::invalid_argument(dir + ": configuration hash " + text(s.configuration_hash) + " differs from " +
                                  text(all.configuration_hash) + " of " + o.dirs.front() +
                                  (keys.empty() ? std::string() : " (differing keys: " + keys + ")") +
                                  "; these are not shards of one run");
    }
    for (const std::string& shard : s.shards) {
      if (std::find(all.shards.begin(), all.shards.end(), shard) != all.shards.end()) {
        throw std::invalid_argument(dir + ": shard " + shard + " is merged twice");
      }
      all.shards.push_back(shard);
    }
    if (s.machine != all.machine && all.machine.find(s.machine) == std::string::npos) {
      all.machine += "; " + s.machine;
    }
    for (const auto& [name, summary] : s.scenarios) all.scenarios[name].merge(summary);
    for (const auto& [name, files] : s.saved_drives) {
      for (const std::string& f : files) {
        const std::filesystem::path to = std::filesystem::path(o.out) / f;
        std::filesystem::create_directories(to.parent_path());
        if (std::filesystem::path(dir) / f != to) {
          std::filesystem::copy_file(std::filesystem::path(dir) / f, to,
                                     std::filesystem::copy_options::overwrite_existing);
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
  cmd->callback([o] { set_exit_code(merge(*o)); });
}

}  // namespace mpcb::apps

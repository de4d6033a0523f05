#include "apps/summary_file.hpp"

#include "config_io/text_file.hpp"
#include "report/comparison.hpp"
#include "sim/batch/atomic_file.hpp"
#include "sim/scenario/scenario.hpp"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mpcb::apps {

std::string machine_description() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

void set_configuration(RunSummary& s, const std::vector<config_io::Entry>& entries) {
  nlohmann::json root = nlohmann::json::object();
  for (const config_io::Entry& e : entries) {
    nlohmann::json* at = &root;
    std::size_t from = 0;
    for (std::size_t dot; (dot = e.key.find('.', from)) != std::string::npos; from = dot + 1) {
      at = &(*at)[e.key.substr(from, dot - from)];
    }
    std::visit([&](const auto& v) { (*at)[e.key.substr(from)] = v; }, e.value);
  }
  s.configuration = std::move(root);
  s.configuration_hash = config_io::configuration_hash(entries);
}

void write_summary(const RunSummary& s, const std::filesystem::path& dir) {
  nlohmann::json scenarios = nlohmann::json::object();
  for (const auto& [name, summary] : s.scenarios) {
    nlohmann::json j = summary.to_json(true);
    const auto it = s.saved_drives.find(name);
    j["saved_drives"] = it == s.saved_drives.end() ? std::vector<std::string>{} : it->second;
    scenarios[name] = j;
  }
  nlohmann::json j = {{"format", "mpcb-summary/1"},
                      {"machine", s.machine},
                      {"build", "Release"},
                      {"base_seed", s.base_seed},
                      {"drives_per_scenario", s.drives_per_scenario},
                      {"shards", s.shards},
                      {"save_all", s.save_all},
                      {"scenarios", scenarios}};
  if (!s.configuration_hash.empty()) {
    j["configuration_hash"] = s.configuration_hash;
    j["configuration"] = s.configuration;
  }
  if (!s.scenario_definitions.empty()) j["scenario_definitions"] = s.scenario_definitions;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  sim::write_file_atomically(dir / "summary.json", j.dump(2) + "\n");
}

RunSummary read_summary(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "summary.json";
  return parse_summary(config_io::read_text_file(path.string()), path.string());
}

RunSummary parse_summary(const std::string& text, const std::string& path) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("format", "") != "mpcb-summary/1") {
      throw std::invalid_argument("not an mpcb summary (format is not mpcb-summary/1)");
    }
    RunSummary s;
    s.machine = j.at("machine").get<std::string>();
    s.base_seed = j.at("base_seed").get<std::uint64_t>();
    s.drives_per_scenario = j.at("drives_per_scenario").get<int>();
    s.shards = j.at("shards").get<std::vector<std::string>>();
    s.save_all = j.value("save_all", false);  // absent in summaries written before it was recorded
    if (j.contains("configuration_hash")) {  // absent in summaries written before it was recorded
      s.configuration_hash = j.at("configuration_hash").get<std::string>();
      s.configuration = j.at("configuration");
      if (!s.configuration.is_object()) throw std::invalid_argument("configuration: expected an object");
    }
    if (j.contains("scenario_definitions")) {
      s.scenario_definitions = j.at("scenario_definitions").get<std::map<std::string, std::string>>();
    }
    for (const auto& [name, sj] : j.at("scenarios").items()) {
      if (const std::string problem = sim::scenario_name_problem(name); !problem.empty()) {
        throw std::invalid_argument("scenarios: name '" + name + "' " + problem);
      }
      s.scenarios[name] = sim::ScenarioSummary::from_json(sj);
      s.saved_drives[name] = sj.at("saved_drives").get<std::vector<std::string>>();
      for (const std::string& f : s.saved_drives[name]) {
        // Only DIR/drives/<name>_<seed>.json: what a summary says is never a path elsewhere.
        const std::string prefix = "drives/" + name + "_";
        const std::string seed = f.size() > prefix.size() + 5 ? f.substr(prefix.size(), f.size() - prefix.size() - 5) : "";
        const bool digits = !seed.empty() && seed.size() <= 20 &&
                            seed.find_first_not_of("0123456789") == std::string::npos;
        if (f.rfind(prefix, 0) != 0 || !f.ends_with(".json") || !digits) {
          throw std::invalid_argument("scenarios." + name + ".saved_drives: '" + f + "' is not drives/" + name +
                                      "_<seed>.json");
        }
      }
    }
    return s;
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

std::string table(const RunSummary& s) {
  std::ostringstream o;
  o << std::fixed;
  o << "configuration " << (s.configuration_hash.empty() ? std::string("not recorded") : s.configuration_hash) << "\n";
  o << "scenario  drives  success  rate [95 % CI]           primitives  MPC sets  build ms mean / max   solve ms mean / p99 / max\n";
  for (const auto& [name, r] : s.scenarios) {
    // Wilson's interval: 98 of 100 is anything from 93 % to 99.4 %.
    const report::RateInterval ci = report::wilson_interval(static_cast<long long>(r.successes()), static_cast<long long>(r.drives()));
    o << std::left << std::setw(10) << name << std::right << std::setw(6) << r.drives() << std::setw(9)
      << r.successes() << std::setw(8) << std::setprecision(1) << 100.0 * r.success_rate() << " % [" << std::setw(5)
      << 100.0 * ci.low << ", " << std::setw(5) << 100.0 * ci.high << "]"
      << std::setw(12) << r.primitives_used().size() << std::setw(10) << r.mpc_sets().size()
      << std::setprecision(3) << std::setw(12) << r.build_ms().mean() << " / " << std::setw(6)
      << r.build_ms().max() << std::setw(12) << r.solve_ms().mean() << " / " << std::setw(6)
      << r.solve_ms().quantile(0.99) << " / " << std::setw(6) << r.solve_ms().max() << "\n";
  }
  for (const auto& [name, r] : s.scenarios) {
    for (const sim::DriveFailure& f : r.failures()) {
      o << "  " << name << " seed " << f.seed << ": " << f.reason << "\n";
    }
  }
  return o.str();
}

}  // namespace mpcb::apps

#include "sim/batch/batch_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <set>
#include <thread>

#include "sim/drive/drive_runner.hpp"
#include "sim/drive/replay_export.hpp"

namespace mpcb::sim {

std::pair<int, int> shard_range(int drives, int shard, int shards) {
  if (drives < 0) throw std::invalid_argument("[mpcb::sim::run_batch] drives must be ≥ 0");
  if (shards < 1 || shard < 0 || shard >= shards) {
    throw std::invalid_argument("[mpcb::sim::run_batch] shard " + std::to_string(shard) + "/" +
                                std::to_string(shards) + " is not of the form i/n with 0 ≤ i < n");
  }
  const auto at = [&](int k) { return static_cast<int>(static_cast<long long>(drives) * k / shards); };
  return {at(shard), at(shard + 1)};
}

std::vector<std::string> primitives_of_set(const std::string& set) {
  std::vector<std::string> names;
  std::string current;
  auto flush = [&] {
    const auto times = current.find("×");
    if (times != std::string::npos) current.resize(times);
    while (!current.empty() && current.front() == ' ') current.erase(current.begin());
    while (!current.empty() && current.back() == ' ') current.pop_back();
    if (!current.empty()) names.push_back(current);
    current.clear();
  };
  for (char c : set) {
    if (c == '{' || c == '}') continue;
    if (c == ',') {
      flush();
    } else {
      current += c;
    }
  }
  flush();
  return names;
}

namespace {

/// What one drive contributes to its scenario's summary.
struct DriveOutcome {
  ScenarioSummary summary;  // of this drive alone
  bool success = false;
};

std::string replay_name(const Scenario& sc, std::uint64_t seed) {
  return "drives/" + sc.name + "_" + std::to_string(seed) + ".json";
}

void write_replay(const std::filesystem::path& out, const std::string& name, const DriveLog& log,
                  const Scenario& sc) {
  const std::filesystem::path path = out / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream f(path);
  if (!f) throw std::runtime_error("[mpcb::sim::run_batch] cannot write " + path.string());
  f << replay_json(log, sc).dump();
}

}  // namespace

BatchResult run_batch(const std::vector<Scenario>& scenarios, const BatchOptions& o,
                      const ControllerFactory& make_controller, const ProgressCallback& progress) {
  if (o.jobs < 1) throw std::invalid_argument("[mpcb::sim::run_batch] jobs must be ≥ 1");
  const auto [first, last] = shard_range(o.drives, o.shard, o.shards);

  struct Item {
    std::size_t scenario;
    int index;
  };
  std::vector<Item> items;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (int i = first; i < last; ++i) items.push_back({s, i});
  }
  std::vector<DriveOutcome> outcomes(items.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;  // progress, replays and the best successes
  BatchResult result;
  // Per scenario: the lowest-seed success so far, kept until the end to be written.
  std::vector<std::uint64_t> best_seed(scenarios.size(), UINT64_MAX);
  std::vector<DriveLog> best_log(scenarios.size());

  std::exception_ptr error;  // the first exception of any worker (a scenario that cannot spawn)

  auto drive_all = [&] {
    for (std::size_t k = next++; k < items.size(); k = next++) {
      const Scenario& sc = scenarios[items[k].scenario];
      const std::uint64_t seed = o.base_seed + static_cast<std::uint64_t>(items[k].index);
      // A fresh controller per drive: a reused one carried state from the worker's earlier
      // drives (TI seed 41 passed inside a full run and failed alone), and which drives a worker
      // gets depends on timing. A new MpcBuilder composes its problems again (microseconds to a
      // few milliseconds each, in the first cycles).
      const std::unique_ptr<Controller> controller = make_controller();
      DriveResult r = run_drive(sc, seed, *controller, DriveOptions{true});

      DriveOutcome& out = outcomes[k];
      std::set<std::string> primitives, sets;
      for (const CycleRecord& c : r.log.cycles) {
        out.summary.add_cycle(c.state_dimension, c.build_time * 1e3, c.solve_time * 1e3,
                              (c.build_time + c.solve_time) * 1e3, c.evaluations);
        if (!c.primitive_set.empty() && sets.insert(c.primitive_set).second) {
          for (const std::string& p : primitives_of_set(c.primitive_set)) primitives.insert(p);
        }
      }
      out.summary.add_drive(seed, r.success, r.reason, primitives, sets);
      out.success = r.success;

      const std::lock_guard<std::mutex> lock(mutex);
      if (!o.out.empty()) {
        if (o.save_all || !r.success) {
          const std::string name = replay_name(sc, seed);
          write_replay(o.out, name, r.log, sc);
          result.saved[sc.name].push_back(name);
        } else if (seed < best_seed[items[k].scenario]) {
          best_seed[items[k].scenario] = seed;
          best_log[items[k].scenario] = std::move(r.log);
        }
      }
      if (progress) {
        progress(DriveEvent{sc.name, seed, r.success, r.reason, ++done, static_cast<int>(items.size())});
      }
    }
  };
  auto worker = [&] {
    try {
      drive_all();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      next = items.size();  // the others stop after their current drive
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < o.jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  for (std::size_t k = 0; k < items.size(); ++k) {
    result.scenarios[scenarios[items[k].scenario].name].merge(outcomes[k].summary);
  }
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    result.scenarios[scenarios[s].name];  // present even with no drives in this shard
    if (!o.out.empty() && !o.save_all && best_seed[s] != UINT64_MAX) {
      const std::string name = replay_name(scenarios[s], best_seed[s]);
      write_replay(o.out, name, best_log[s], scenarios[s]);
      result.saved[scenarios[s].name].push_back(name);
    }
    std::sort(result.saved[scenarios[s].name].begin(), result.saved[scenarios[s].name].end());
  }
  return result;
}

}  // namespace mpcb::sim

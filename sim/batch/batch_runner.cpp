#include "sim/batch/batch_runner.hpp"

#include "sim/drive/failure_explanation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <exception>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <set>
#include <thread>

#include "sim/drive/drive_runner.hpp"
#include "sim/drive/replay_export.hpp"
#include "sim/hindsight/safe_plan_check.hpp"
#include "sim/scenario/spawner.hpp"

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

void check_scenarios(const std::vector<Scenario>& scenarios) {
  std::set<std::string> names;
  for (const Scenario& sc : scenarios) {
    if (const std::string problem = scenario_name_problem(sc.name); !problem.empty()) {
      throw std::invalid_argument("[mpcb::sim::run_batch] scenario name '" + sc.name + "' " + problem);
    }
    if (!names.insert(sc.name).second) {
      throw std::invalid_argument("[mpcb::sim::run_batch] two scenarios are named '" + sc.name +
                                  "'; their drives would be mixed in one row (give each file its own name)");
    }
  }
}

/// What makes the batch, for DIR/run.json: a directory is continued only by the same batch.
nlohmann::json identity_of(const std::vector<Scenario>& scenarios, const BatchOptions& o) {
  nlohmann::json j = o.identity;
  j["base_seed"] = o.base_seed;
  j["drives_per_scenario"] = o.drives;
  j["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
  j["save_all"] = o.save_all;
  nlohmann::json list = nlohmann::json::array();
  for (const Scenario& sc : scenarios) list.push_back({{"name", sc.name}, {"definition", sc.definition_hash}});
  j["scenarios"] = list;
  return j;
}

/// One drive, to its record. A world that cannot be spawned is the drive's outcome, not the
/// batch's end: the batch's other drives are still worth having.
DriveRecord drive(const Scenario& sc, std::uint64_t seed, const ControllerFactory& make_controller,
                  const std::function<bool(double)>& on_cycle, bool check_safe_plans, DriveLog& log) {
  DriveRecord rec;
  rec.scenario = sc.name;
  rec.seed = seed;
  // A fresh controller per drive: a reused one carried state from the worker's earlier
  // drives (TI seed 41 passed inside a full run and failed alone), and which drives a worker
  // gets depends on timing. A new MpcBuilder composes its problems again (microseconds to a
  // few milliseconds each, in the first cycles).
  const std::unique_ptr<Controller> controller = make_controller();
  DriveResult r;
  try {
    r = run_drive(sc, seed, *controller, DriveOptions{true, on_cycle});
  } catch (const SpawnError& e) {
    r = DriveResult{};
    r.reason = "spawn_error";
    r.message = e.what();
  }
  std::set<std::string> primitives, sets;
  int fallback = 0, stretch = 0, longest = 0;
  for (const CycleRecord& c : r.log.cycles) {
    const bool on_fallback = c.status != ControlStatus::kOk;
    fallback += on_fallback ? 1 : 0;
    stretch = on_fallback ? stretch + 1 : 0;
    longest = std::max(longest, stretch);
    rec.summary.add_cycle(c.state_dimension, c.build_time * 1e3, c.solve_time * 1e3,
                          (c.build_time + c.solve_time) * 1e3, c.evaluations);
    if (!c.primitive_set.empty() && sets.insert(c.primitive_set).second) {
      for (const std::string& p : primitives_of_set(c.primitive_set)) primitives.insert(p);
    }
  }
  std::string explanation = explain_failure(r);
  const auto add_sentence = [&explanation](const std::string& sentence) {
    explanation += (explanation.empty() ? "" : ". ") + sentence;
  };
  SafePlanVerdict safe_plan;
  if (check_safe_plans) {
    try {
      safe_plan = check_failed_drive(sc, r);
    } catch (const std::exception& e) {
      // The drive's outcome stands; only the hindsight is missing, and says so.
      safe_plan = SafePlanVerdict{};
      add_sentence(std::string("The safe-plan check failed: ") + e.what());
    }
    if (safe_plan.checked) add_sentence(safe_plan.sentence());
  }
  rec.summary.add_drive(seed, r.success, r.reason, primitives, sets, explanation, safe_plan);
  rec.summary.add_fallback(seed, fallback, longest);
  rec.success = r.success;
  rec.reason = r.reason;
  rec.message = r.message;
  log = std::move(r.log);
  return rec;
}

}  // namespace

BatchResult run_batch(const std::vector<Scenario>& scenarios, const BatchOptions& o,
                      const ControllerFactory& make_controller, const ProgressCallback& progress) {
  if (o.jobs < 1) throw std::invalid_argument("[mpcb::sim::run_batch] jobs must be ≥ 1");
  const auto [first, last] = shard_range(o.drives, o.shard, o.shards);
  if (o.base_seed > UINT64_MAX - static_cast<std::uint64_t>(o.drives)) {
    throw std::invalid_argument("[mpcb::sim::run_batch] base seed + drives overflows the 64-bit seeds");
  }
  check_scenarios(scenarios);
  ResultsDir* const dir = o.results;
  if (dir) dir->bind(identity_of(scenarios, o), o.resume);

  struct Item {
    std::size_t scenario;
    std::uint64_t seed;
  };
  std::vector<Item> items;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (int i = first; i < last; ++i) items.push_back({s, o.base_seed + static_cast<std::uint64_t>(i)});
  }
  // Which drives are done, in drive order: recorded by an earlier, interrupted run of this batch
  // or driven now. Their records are on disk (read again for the summary) or, without a
  // directory, kept here: a batch of 10 000 drives does not hold 10 000 summaries.
  std::vector<char> finished(items.size(), 0);
  std::vector<std::optional<DriveRecord>> kept(dir ? 0 : items.size());
  // Per scenario: the lowest seed of a success whose replay is on disk (all successes' replays
  // but this one's are removed at the end unless save_all).
  std::vector<std::uint64_t> best_seed(scenarios.size(), UINT64_MAX);
  std::vector<std::size_t> todo;
  BatchResult result;
  result.total = static_cast<int>(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::optional<DriveRecord> recorded =
        dir ? dir->read_record(scenarios[items[k].scenario].name, items[k].seed) : std::nullopt;
    if (!recorded) {
      todo.push_back(k);
      continue;
    }
    finished[k] = 1;
    if (recorded->success && !recorded->replay.empty()) {
      best_seed[items[k].scenario] = std::min(best_seed[items[k].scenario], items[k].seed);
    }
  }
  result.recorded = static_cast<int>(items.size() - todo.size());

  std::atomic<std::size_t> next{0};
  std::atomic<int> done{result.recorded};
  std::mutex mutex;  // progress, the best successes, the first error
  std::exception_ptr error;

  // The drive each worker is in, for the heartbeat; and when a stop was first seen.
  using Clock = std::chrono::steady_clock;
  struct Slot {
    std::atomic<bool> busy{false};
    std::atomic<std::size_t> item{0};
    std::atomic<double> time{0.0};
    std::atomic<Clock::rep> started{0};
  };
  std::vector<Slot> slots(static_cast<std::size_t>(std::max(1, o.jobs)));
  std::atomic<Clock::rep> stop_seen{0};  // 0: not yet
  const auto keep_driving = [&](Slot& slot, double t) {
    slot.time.store(t, std::memory_order_relaxed);
    if (!o.stop || !o.stop->load(std::memory_order_relaxed)) return true;
    Clock::rep seen = 0;
    const Clock::rep now = Clock::now().time_since_epoch().count();
    stop_seen.compare_exchange_strong(seen, now);  // leaves in `seen` the time of the first stop seen
    const Clock::rep since = seen == 0 ? now : seen;
    return std::chrono::duration<double>(Clock::duration(now - since)).count() < o.stop_grace_s;
  };

  auto drive_all = [&](Slot& slot) {
    for (std::size_t t = next++; t < todo.size(); t = next++) {
      if (o.stop && o.stop->load()) break;
      const std::size_t k = todo[t];
      const Scenario& sc = scenarios[items[k].scenario];
      const std::uint64_t seed = items[k].seed;
      slot.item = k;
      slot.time = 0.0;
      slot.started = Clock::now().time_since_epoch().count();
      slot.busy = true;
      DriveLog log;
      DriveRecord rec;
      try {
        rec = drive(sc, seed, make_controller, [&](double time) { return keep_driving(slot, time); },
                    o.check_safe_plans, log);
      } catch (const DriveAbandoned&) {
        slot.busy = false;
        break;  // stopping: the drive is not recorded, the next run drives it again
      }
      slot.busy = false;
      bool write_replay = dir && !log.cycles.empty() && (o.save_all || !rec.success);
      if (dir && rec.success && !o.save_all) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (seed < best_seed[items[k].scenario]) {
          best_seed[items[k].scenario] = seed;
          write_replay = true;
        }
      }
      if (dir) {
        // The replay before the record: a record on disk means its replay is too.
        if (write_replay) {
          rec.replay = ResultsDir::replay_name(sc.name, seed);
          dir->write(rec.replay, replay_json(log, sc).dump());
        }
      }
      // What the process holds once the drive's log is gone: flat across drives, or a leak.
      log = DriveLog{};
      release_free_memory();
      rec.memory = process_memory();
      if (dir) dir->write_record(rec);
      const std::lock_guard<std::mutex> lock(mutex);
      if (progress) {
        progress(DriveEvent{sc.name, seed, rec.success, rec.reason, rec.message, ++done,
                            static_cast<int>(items.size())});
      }
      finished[k] = 1;
      if (!dir) kept[k] = std::move(rec);
      ++result.driven;
    }
  };
  auto worker = [&](Slot& slot) {
    try {
      drive_all(slot);
    } catch (...) {
      slot.busy = false;
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      next = todo.size();  // the others stop after their current drive
    }
  };

  // The heartbeat: a thread that wakes every heartbeat_s until the workers are done.
  std::mutex beat_mutex;
  std::condition_variable beat_wake;
  bool workers_done = false;
  std::thread beat;
  if (o.heartbeat && !todo.empty()) {
    beat = std::thread([&] {
      std::unique_lock<std::mutex> lock(beat_mutex);
      const auto period = std::chrono::duration<double>(std::max(o.heartbeat_s, 0.01));
      while (!beat_wake.wait_for(lock, period, [&] { return workers_done; })) {
        std::vector<RunningDrive> running;
        for (const Slot& slot : slots) {
          if (!slot.busy) continue;
          const Scenario& sc = scenarios[items[slot.item].scenario];
          const double wall =
              std::chrono::duration<double>(Clock::now() - Clock::time_point(Clock::duration(slot.started.load())))
                  .count();
          running.push_back({sc.name, items[slot.item].seed, slot.time.load(), sc.time_limit(), wall});
        }
        if (!running.empty()) o.heartbeat(running);
      }
    });
  }
  std::vector<std::thread> threads;
  for (int j = 1; j < o.jobs && static_cast<std::size_t>(j) < todo.size(); ++j) {
    threads.emplace_back(worker, std::ref(slots[static_cast<std::size_t>(j)]));
  }
  worker(slots[0]);
  for (std::thread& t : threads) t.join();
  if (beat.joinable()) {
    {
      const std::lock_guard<std::mutex> lock(beat_mutex);
      workers_done = true;
    }
    beat_wake.notify_all();
    beat.join();
  }
  if (error) std::rethrow_exception(error);
  for (const char f : finished) {
    if (!f) return result;  // stopped: what is recorded stays, nothing is summarised
  }
  result.complete = true;

  // The summary, from the records in drive order whichever run drove them, through the record's
  // JSON (which reads back exactly) when there is a directory: the same summary either way.
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string& name = scenarios[items[k].scenario].name;
    const DriveRecord r = dir ? *dir->read_record(name, items[k].seed) : std::move(*kept[k]);
    result.scenarios[name].merge(r.summary);
    if (r.replay.empty()) continue;
    if (o.save_all || !r.success || items[k].seed == best_seed[items[k].scenario]) {
      if (!std::filesystem::exists(dir->path() / r.replay)) {
        throw std::runtime_error("[mpcb::sim::run_batch] " + (dir->path() / r.replay).string() +
                                 " is missing, though the drive's record names it; remove the record "
                                 "to drive it again");
      }
      result.saved[name].push_back(r.replay);
    } else {
      // A success's replay that a lower seed's replaced: the record first stops naming it (a
      // crash in between leaves a stray file, never a record naming a missing one).
      DriveRecord without = r;
      without.replay.clear();
      dir->write_record(without);
      dir->remove(r.replay);
    }
  }
  for (const Scenario& sc : scenarios) {
    result.scenarios[sc.name];  // present even with no drives in this shard
    std::sort(result.saved[sc.name].begin(), result.saved[sc.name].end());
  }
  return result;
}

}  // namespace mpcb::sim

#include "sim/batch/scenario_summary.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mpcb::sim {

void ScenarioSummary::add_cycle(int state_dim, double build_ms, double solve_ms, double cycle_ms,
                                int work) {
  work_.add(work);
  build_.add(build_ms);
  solve_.add(solve_ms);
  cycle_.add(cycle_ms);
  DimensionTimes& d = by_dim_[state_dim];
  ++d.cycles;
  d.build_sum_ms += build_ms;
  d.solve_sum_ms += solve_ms;
  d.build_max_ms = std::max(d.build_max_ms, build_ms);
  d.solve_max_ms = std::max(d.solve_max_ms, solve_ms);
  d.work_sum += static_cast<std::uint64_t>(work);
  d.work_max = std::max(d.work_max, work);
}

void ScenarioSummary::add_drive(std::uint64_t seed, bool success, const std::string& reason,
                                const std::set<std::string>& primitives,
                                const std::set<std::string>& sets,
                                const std::string& explanation,
                                const SafePlanVerdict& safe_plan) {
  ++drives_;
  if (success) {
    ++successes_;
  } else {
    DriveFailure f{seed, reason, explanation, safe_plan};
    f.safe_plan.plan.clear();
    failures_.insert(std::upper_bound(failures_.begin(), failures_.end(), f), f);
  }
  primitives_.insert(primitives.begin(), primitives.end());
  sets_.insert(sets.begin(), sets.end());
}

void ScenarioSummary::add_fallback(std::uint64_t seed, int cycles, int longest) {
  if (cycles <= 0) return;
  const DriveFallback f{seed, cycles, longest};
  fallbacks_.insert(std::upper_bound(fallbacks_.begin(), fallbacks_.end(), f), f);
}

std::uint64_t ScenarioSummary::fallback_cycles() const {
  std::uint64_t n = 0;
  for (const DriveFallback& f : fallbacks_) n += static_cast<std::uint64_t>(f.cycles);
  return n;
}

void ScenarioSummary::merge(const ScenarioSummary& o) {
  drives_ += o.drives_;
  for (const DriveFallback& f : o.fallbacks_) {
    fallbacks_.insert(std::upper_bound(fallbacks_.begin(), fallbacks_.end(), f), f);
  }
  successes_ += o.successes_;
  for (const DriveFailure& f : o.failures_) {
    failures_.insert(std::upper_bound(failures_.begin(), failures_.end(), f), f);
  }
  primitives_.insert(o.primitives_.begin(), o.primitives_.end());
  sets_.insert(o.sets_.begin(), o.sets_.end());
  for (const auto& [dim, t] : o.by_dim_) {
    DimensionTimes& d = by_dim_[dim];
    d.cycles += t.cycles;
    d.build_sum_ms += t.build_sum_ms;
    d.solve_sum_ms += t.solve_sum_ms;
    d.build_max_ms = std::max(d.build_max_ms, t.build_max_ms);
    d.solve_max_ms = std::max(d.solve_max_ms, t.solve_max_ms);
    d.work_sum += t.work_sum;
    d.work_max = std::max(d.work_max, t.work_max);
  }
  work_.merge(o.work_);
  build_.merge(o.build_);
  solve_.merge(o.solve_);
  cycle_.merge(o.cycle_);
}

nlohmann::json ScenarioSummary::to_json(bool with_histograms) const {
  nlohmann::json failures = nlohmann::json::array();
  int checked = 0, existed = 0;
  for (const DriveFailure& f : failures_) {
    nlohmann::json entry = {{"seed", f.seed}, {"reason", f.reason}, {"explanation", f.explanation}};
    if (f.safe_plan.checked) {
      const SafePlanVerdict& v = f.safe_plan;
      entry["safe_plan"] = {{"exists", v.exists},     {"from_time", v.from_time},
                            {"horizon", v.horizon},   {"separation", v.separation},
                            {"starts", v.starts},     {"status", v.status}};
      if (!v.goal.empty()) {  // a timeout's search: the task completed in time
        entry["safe_plan"]["goal"] = v.goal;
        entry["safe_plan"]["beyond"] = v.beyond;
      }
      ++checked;
      existed += v.exists ? 1 : 0;
    }
    failures.push_back(entry);
  }
  nlohmann::json fallback_drives = nlohmann::json::array();
  int longest = 0;
  for (const DriveFallback& f : fallbacks_) {
    fallback_drives.push_back({{"seed", f.seed}, {"cycles", f.cycles}, {"longest", f.longest}});
    longest = std::max(longest, f.longest);
  }
  nlohmann::json dims = nlohmann::json::array();
  for (const auto& [dim, t] : by_dim_) {
    const double n = static_cast<double>(t.cycles);
    dims.push_back({{"nx", dim},
                    {"cycles", t.cycles},
                    {"build_mean_ms", t.build_sum_ms / n},
                    {"build_max_ms", t.build_max_ms},
                    {"solve_mean_ms", t.solve_sum_ms / n},
                    {"solve_max_ms", t.solve_max_ms},
                    {"work_mean", static_cast<double>(t.work_sum) / n},
                    {"work_max", t.work_max}});
  }
  nlohmann::json j = {{"drives", drives_},
                      {"successes", successes_},
                      {"success_rate", success_rate()},
                      {"failures", failures},
                      {"safe_plan", {{"checked", checked}, {"existed", existed}}},
                      {"fallback",
                       {{"cycles", fallback_cycles()},
                        {"drives", fallbacks_.size()},
                        {"longest_cycles", longest},
                        {"per_drive", fallback_drives}}},
                      {"primitives_used", primitives_},
                      {"mpc_sets", sets_},
                      {"build_ms", build_.statistics()},
                      {"solve_ms", solve_.statistics()},
                      {"cycle_ms", cycle_.statistics()},
                      {"work_per_cycle", work_.statistics()},
                      {"by_state_dim", dims}};
  if (with_histograms) {
    j["histograms"] = {{"build", build_.to_json()}, {"solve", solve_.to_json()},
                       {"cycle", cycle_.to_json()}, {"work", work_.to_json()}};
    nlohmann::json sums = nlohmann::json::array();
    for (const auto& [dim, t] : by_dim_) {
      sums.push_back({dim, t.cycles, t.build_sum_ms, t.build_max_ms, t.solve_sum_ms, t.solve_max_ms,
                      t.work_sum, t.work_max});
    }
    j["by_state_dim_sums"] = sums;
  }
  return j;
}

ScenarioSummary ScenarioSummary::from_json(const nlohmann::json& j) {
  try {
    ScenarioSummary s;
    s.drives_ = j.at("drives").get<std::uint64_t>();
    s.successes_ = j.at("successes").get<std::uint64_t>();
    for (const auto& f : j.at("failures")) {
      DriveFailure d{f.at("seed").get<std::uint64_t>(), f.at("reason").get<std::string>(),
                     f.at("explanation").get<std::string>(), {}};
      if (f.contains("safe_plan")) {
        const auto& v = f.at("safe_plan");
        d.safe_plan.checked = true;
        d.safe_plan.exists = v.at("exists").get<bool>();
        d.safe_plan.from_time = v.at("from_time").get<double>();
        d.safe_plan.horizon = v.at("horizon").get<double>();
        d.safe_plan.separation = v.at("separation").get<double>();
        d.safe_plan.starts = v.at("starts").get<int>();
        d.safe_plan.status = v.at("status").get<std::string>();
        d.safe_plan.goal = v.value("goal", std::string());
        d.safe_plan.beyond = v.value("beyond", 0.0);
      }
      s.failures_.push_back(std::move(d));
    }
    std::sort(s.failures_.begin(), s.failures_.end());
    for (const auto& f : j.at("fallback").at("per_drive")) {
      s.fallbacks_.push_back({f.at("seed").get<std::uint64_t>(), f.at("cycles").get<int>(),
                              f.at("longest").get<int>()});
    }
    std::sort(s.fallbacks_.begin(), s.fallbacks_.end());
    s.primitives_ = j.at("primitives_used").get<std::set<std::string>>();
    s.sets_ = j.at("mpc_sets").get<std::set<std::string>>();
    const auto& h = j.at("histograms");
    s.build_ = TimingHistogram::from_json(h.at("build"));
    s.solve_ = TimingHistogram::from_json(h.at("solve"));
    s.cycle_ = TimingHistogram::from_json(h.at("cycle"));
    s.work_ = WorkHistogram::from_json(h.at("work"));
    for (const auto& row : j.at("by_state_dim_sums")) {
      DimensionTimes& d = s.by_dim_[row.at(0).get<int>()];
      d.cycles = row.at(1).get<std::uint64_t>();
      d.build_sum_ms = row.at(2).get<double>();
      d.build_max_ms = row.at(3).get<double>();
      d.solve_sum_ms = row.at(4).get<double>();
      d.solve_max_ms = row.at(5).get<double>();
      d.work_sum = row.at(6).get<std::uint64_t>();
      d.work_max = row.at(7).get<int>();
    }
    if (s.successes_ + s.failures_.size() != s.drives_) {
      throw std::invalid_argument("successes and failures do not add up to drives");
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("[mpcb::sim::ScenarioSummary] malformed summary: ") + e.what());
  }
}

}  // namespace mpcb::sim

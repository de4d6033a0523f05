#pragma once
/// What a run reports per scenario (docs/scenarios.md, "What a run reports"): drives, successes,
/// failures with seed and reason, primitives used, distinct primitive sets, and per-cycle timings
/// overall and per state dimension. Summaries of shards merge into the summary of the whole run.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/batch/timing_histogram.hpp"
#include "sim/hindsight/safe_plan_check.hpp"
#include "sim/batch/work_histogram.hpp"

namespace mpcb::sim {

struct DriveFailure {
  std::uint64_t seed = 0;
  std::string reason;  ///< collision:<kind>/<id>, off_road, timeout, solver_failure
  std::string explanation;  ///< what happened, in words (sim/drive/failure_explanation.hpp)
  /// Whether a safe plan existed (sim/hindsight/safe_plan_check.hpp), without the plan itself.
  SafePlanVerdict safe_plan;
  bool operator<(const DriveFailure& o) const { return seed < o.seed; }
};

/// A drive that spent cycles on the minimal-risk manoeuvre (no trusted plan).
struct DriveFallback {
  std::uint64_t seed = 0;
  int cycles = 0;   ///< cycles on the fallback
  int longest = 0;  ///< the longest stretch of consecutive ones
  bool operator<(const DriveFallback& o) const { return seed < o.seed; }
};

/// Per state dimension: how many cycles, mean and max build and solve time, and the solver's
/// work (evaluations per cycle).
struct DimensionTimes {
  std::uint64_t cycles = 0;
  double build_sum_ms = 0.0, build_max_ms = 0.0;
  double solve_sum_ms = 0.0, solve_max_ms = 0.0;
  std::uint64_t work_sum = 0;
  int work_max = 0;
};

class ScenarioSummary {
 public:
  /// One control cycle of a drive.
  /// `work`: the solver's evaluations in the cycle.
  void add_cycle(int state_dim, double build_ms, double solve_ms, double cycle_ms, int work);
  /// The end of a drive.
  void add_drive(std::uint64_t seed, bool success, const std::string& reason,
                 const std::set<std::string>& primitives, const std::set<std::string>& sets,
                 const std::string& explanation = "", const SafePlanVerdict& safe_plan = {});
  /// The fallback cycles of a drive (nothing is kept for a drive without any).
  void add_fallback(std::uint64_t seed, int cycles, int longest);
  void merge(const ScenarioSummary& other);

  std::uint64_t drives() const { return drives_; }
  std::uint64_t successes() const { return successes_; }
  double success_rate() const { return drives_ ? static_cast<double>(successes_) / static_cast<double>(drives_) : 0.0; }
  const std::vector<DriveFailure>& failures() const { return failures_; }
  const std::vector<DriveFallback>& fallbacks() const { return fallbacks_; }
  std::uint64_t fallback_cycles() const;
  const std::set<std::string>& primitives_used() const { return primitives_; }
  const std::set<std::string>& mpc_sets() const { return sets_; }
  const std::map<int, DimensionTimes>& by_state_dim() const { return by_dim_; }
  const TimingHistogram& build_ms() const { return build_; }
  const TimingHistogram& solve_ms() const { return solve_; }
  const TimingHistogram& cycle_ms() const { return cycle_; }
  const WorkHistogram& work() const { return work_; }

  /// The summary.json entry of the scenario; `with_histograms` adds what merging needs.
  nlohmann::json to_json(bool with_histograms) const;
  /// Reads an entry written with histograms; throws std::invalid_argument naming the field.
  static ScenarioSummary from_json(const nlohmann::json& j);

 private:
  std::uint64_t drives_ = 0, successes_ = 0;
  std::vector<DriveFailure> failures_;  // sorted by seed
  std::vector<DriveFallback> fallbacks_;  // sorted by seed
  std::set<std::string> primitives_, sets_;
  std::map<int, DimensionTimes> by_dim_;
  TimingHistogram build_, solve_, cycle_;
  WorkHistogram work_;
};

}  // namespace mpcb::sim

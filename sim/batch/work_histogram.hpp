#pragma once
/// The work of the solver per control cycle (evaluations of every term, bounded by the solver's
/// evaluation budget), counted exactly per value: small integers, so mean, quantiles and maximum
/// are exact and shards merge by adding counts.

#include <cstdint>
#include <map>

#include <nlohmann/json_fwd.hpp>

namespace mpcb::sim {

class WorkHistogram {
 public:
  void add(int work) { ++counts_[work]; }
  void merge(const WorkHistogram& o) {
    for (const auto& [w, n] : o.counts_) counts_[w] += n;
  }
  std::uint64_t count() const;
  double mean() const;
  /// The smallest w with at least q of the cycles at or below it (0 when empty).
  int quantile(double q) const;
  int max() const { return counts_.empty() ? 0 : counts_.rbegin()->first; }

  /// {"mean", "p99", "max"}.
  nlohmann::json statistics() const;
  /// [[work, cycles], …], what merging needs.
  nlohmann::json to_json() const;
  /// Throws std::invalid_argument for a malformed or negative entry.
  static WorkHistogram from_json(const nlohmann::json& j);

 private:
  std::map<int, std::uint64_t> counts_;
};

}  // namespace mpcb::sim

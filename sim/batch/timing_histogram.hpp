#pragma once
/// Per-cycle timings of many drives, kept as a histogram with logarithmic bins so that results of
/// shards merge exactly (counts add) and quantiles stay within one bin (about 1 %) of the truth.
/// Mean and max are exact.

#include <cstdint>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mpcb::sim {

class TimingHistogram {
 public:
  /// Bins cover [kMinMs, kMaxMs) with kBinsPerDecade bins per factor of ten; values outside are
  /// clamped into the end bins (mean and max still see the exact value).
  static constexpr double kMinMs = 1e-4;
  static constexpr double kMaxMs = 1e4;
  static constexpr int kBinsPerDecade = 230;  // bin width ≈ 1 %

  TimingHistogram();
  void add(double ms);
  void merge(const TimingHistogram& other);

  std::uint64_t count() const { return count_; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double max() const { return max_; }
  /// The q-quantile (0 ≤ q ≤ 1), the geometric centre of the bin that holds it.
  double quantile(double q) const;

  /// {"mean", "p50", "p99", "max"} for the summary, and the whole histogram for merging.
  nlohmann::json statistics() const;
  nlohmann::json to_json() const;
  static TimingHistogram from_json(const nlohmann::json& j);

 private:
  int bin_of(double ms) const;
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

}  // namespace mpcb::sim

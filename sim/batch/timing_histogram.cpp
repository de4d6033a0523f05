#include "sim/batch/timing_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mpcb::sim {

namespace {
constexpr int kBins = static_cast<int>(8 * TimingHistogram::kBinsPerDecade);  // 1e-4 … 1e4 ms
}

TimingHistogram::TimingHistogram() : bins_(kBins, 0) {}

int TimingHistogram::bin_of(double ms) const {
  if (!(ms > kMinMs)) return 0;
  const int b = static_cast<int>(std::floor(std::log10(ms / kMinMs) * kBinsPerDecade));
  return std::clamp(b, 0, kBins - 1);
}

void TimingHistogram::add(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) {
    throw std::invalid_argument("[mpcb::sim::TimingHistogram] timing is not a finite, non-negative number");
  }
  ++bins_[static_cast<std::size_t>(bin_of(ms))];
  ++count_;
  sum_ += ms;
  max_ = std::max(max_, ms);
}

void TimingHistogram::merge(const TimingHistogram& other) {
  for (std::size_t i = 0; i < bins_.size(); ++i) bins_[i] += other.bins_[i];
  count_ += other.count_;
  sum_ += other.sum_;
  max_ = std::max(max_, other.max_);
}

double TimingHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      const double centre = kMinMs * std::pow(10.0, (b + 0.5) / kBinsPerDecade);
      return std::min(centre, max_);
    }
  }
  return max_;
}

nlohmann::json TimingHistogram::statistics() const {
  return {{"mean", mean()}, {"p50", quantile(0.5)}, {"p99", quantile(0.99)}, {"max", max()}};
}

nlohmann::json TimingHistogram::to_json() const {
  nlohmann::json sparse = nlohmann::json::array();  // [bin, count] pairs of the non-empty bins
  for (int b = 0; b < kBins; ++b) {
    if (bins_[static_cast<std::size_t>(b)] != 0) sparse.push_back({b, bins_[static_cast<std::size_t>(b)]});
  }
  return {{"count", count_}, {"sum_ms", sum_}, {"max_ms", max_}, {"bins", sparse}};
}

TimingHistogram TimingHistogram::from_json(const nlohmann::json& j) {
  TimingHistogram h;
  h.count_ = j.at("count").get<std::uint64_t>();
  h.sum_ = j.at("sum_ms").get<double>();
  h.max_ = j.at("max_ms").get<double>();
  std::uint64_t total = 0;
  for (const auto& pair : j.at("bins")) {
    const int b = pair.at(0).get<int>();
    if (b < 0 || b >= kBins) throw std::invalid_argument("[mpcb::sim::TimingHistogram] bin index out of range");
    h.bins_[static_cast<std::size_t>(b)] = pair.at(1).get<std::uint64_t>();
    total += h.bins_[static_cast<std::size_t>(b)];
  }
  if (total != h.count_) throw std::invalid_argument("[mpcb::sim::TimingHistogram] bin counts do not add up to count");
  return h;
}

}  // namespace mpcb::sim

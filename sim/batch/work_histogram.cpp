#include "sim/batch/work_histogram.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mpcb::sim {

std::uint64_t WorkHistogram::count() const {
  std::uint64_t n = 0;
  for (const auto& [w, c] : counts_) n += c;
  return n;
}

double WorkHistogram::mean() const {
  double sum = 0.0;
  std::uint64_t n = 0;
  for (const auto& [w, c] : counts_) {
    sum += static_cast<double>(w) * static_cast<double>(c);
    n += c;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

int WorkHistogram::quantile(double q) const {
  const std::uint64_t n = count();
  if (n == 0) return 0;
  std::uint64_t seen = 0;
  for (const auto& [w, c] : counts_) {
    seen += c;
    if (static_cast<double>(seen) >= q * static_cast<double>(n)) return w;
  }
  return max();
}

nlohmann::json WorkHistogram::statistics() const {
  return {{"mean", mean()}, {"p99", quantile(0.99)}, {"max", max()}};
}

nlohmann::json WorkHistogram::to_json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [w, c] : counts_) rows.push_back({w, c});
  return rows;
}

WorkHistogram WorkHistogram::from_json(const nlohmann::json& j) {
  WorkHistogram h;
  if (!j.is_array()) throw std::invalid_argument("work histogram is not an array");
  for (const auto& row : j) {
    const int w = row.at(0).get<int>();
    if (w < 0) throw std::invalid_argument("work histogram has a negative work value");
    h.counts_[w] += row.at(1).get<std::uint64_t>();
  }
  return h;
}

}  // namespace mpcb::sim

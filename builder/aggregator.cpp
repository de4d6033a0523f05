#include "builder/aggregator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpcb::builder {

void AggregatorSettings::validate() const {
  auto check = [](bool ok, const char* name) {
    if (!ok) throw std::invalid_argument(std::string("[mpcb::builder::AggregatorSettings] ") + name + " is out of range");
  };
  check(kbm_max_speed >= 0.0 && std::isfinite(kbm_max_speed), "kbm_max_speed");
  check(hysteresis >= 0.0 && hysteresis < kbm_max_speed + 1e-12, "hysteresis");
  check(consider_distance > 0.0, "consider_distance");
  check(max_parallel >= 0, "max_parallel");
  check(max_crossing >= 0, "max_crossing");
  check(max_pedestrians >= 0, "max_pedestrians");
  check(lc_merged_offset >= 0.0 && std::isfinite(lc_merged_offset), "lc_merged_offset");
  check(crossing_heading > 0.0 && crossing_heading < M_PI / 2, "crossing_heading");
}


Aggregator::Aggregator(const PrimitivePool& pool) : pool_(pool) {}

void Aggregator::add_rule(std::unique_ptr<SelectionRule> rule) {
  if (!rule) throw std::invalid_argument("[mpcb::builder::Aggregator::add_rule] the rule is null");
  rules_.push_back(std::move(rule));
}

std::vector<std::string> Aggregator::rule_names() const {
  std::vector<std::string> names;
  for (const auto& r : rules_) names.push_back(r->name());
  return names;
}

void Aggregator::reset() {
  for (const auto& r : rules_) r->reset();
}

void Aggregator::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& out) {
  if (!std::isfinite(task.d_ref) || !std::isfinite(task.v_ref) || !std::isfinite(task.gap) ||
      !std::isfinite(task.s_stop)) {
    throw selection_error("a task command parameter is not finite");
  }
  out.requests.clear();
  for (const auto& rule : rules_) rule->select(obs, task, out);
  // Composition order by role, stable within one (insertion sort: a dozen requests, mostly
  // in order already, and no allocation).
  auto rank = [&](const PrimitiveRequest& r) { return static_cast<int>(pool_.type(r.type).role()); };
  for (std::size_t i = 1; i < out.requests.size(); ++i) {
    const int ri = rank(out.requests[i]);
    std::size_t j = i;
    while (j > 0 && rank(out.requests[j - 1]) > ri) {
      std::swap(out.requests[j - 1], out.requests[j]);
      --j;
    }
  }
}

}  // namespace mpcb::builder

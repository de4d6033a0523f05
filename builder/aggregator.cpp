#include "builder/aggregator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpcb::builder {

namespace {

void require_finite(double v, const std::string& name) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("[mpcb::builder] observation field " + name + " is not finite");
  }
}

}  // namespace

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

void validate(const Observation& o) {
  require_finite(o.time, "time");
  const EgoObservation& e = o.ego;
  require_finite(e.s, "ego.s");
  require_finite(e.d, "ego.d");
  require_finite(e.heading, "ego.heading");
  require_finite(e.v, "ego.v");
  require_finite(e.a, "ego.a");
  require_finite(e.delta, "ego.delta");
  require_finite(e.vy, "ego.vy");
  require_finite(e.yaw_rate, "ego.yaw_rate");
  require_finite(o.d_min, "d_min");
  require_finite(o.d_max, "d_max");
  if (o.curvature.s_start.size() != o.curvature.kappa.size()) {
    throw std::invalid_argument("[mpcb::builder] observation curvature profile has " +
                                std::to_string(o.curvature.s_start.size()) + " starts but " +
                                std::to_string(o.curvature.kappa.size()) + " curvatures");
  }
  for (std::size_t i = 0; i < o.curvature.kappa.size(); ++i) {
    require_finite(o.curvature.s_start[i], "curvature.s_start[" + std::to_string(i) + "]");
    require_finite(o.curvature.kappa[i], "curvature.kappa[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < o.conflict_zones.size(); ++i) {
    const ConflictZone& z = o.conflict_zones[i];
    const std::string n = "conflict_zones[" + std::to_string(i) + "].";
    require_finite(z.s_enter, n + "s_enter");
    require_finite(z.s_exit, n + "s_exit");
    if (z.s_exit < z.s_enter) throw std::invalid_argument("[mpcb::builder] observation field " + n + "s_exit is before s_enter");
    for (std::size_t j = 0; j < z.occupancy.size(); ++j) {
      const ConflictZone::Occupancy& c = z.occupancy[j];
      const std::string m = n + "occupancy[" + std::to_string(j) + "].";
      require_finite(c.t_from, m + "t_from");
      require_finite(c.t_to, m + "t_to");
      if (c.t_to < c.t_from) throw std::invalid_argument("[mpcb::builder] observation field " + m + "t_to is before t_from");
    }
  }
  for (std::size_t i = 0; i < o.zones.size(); ++i) {
    const RoadZone& z = o.zones[i];
    const std::string n = "zones[" + std::to_string(i) + "] (id " + std::to_string(z.id) + ").";
    require_finite(z.s_begin, n + "s_begin");
    require_finite(z.s_end, n + "s_end");
    require_finite(z.d_right, n + "d_right");
    require_finite(z.d_left, n + "d_left");
    require_finite(z.value, n + "value");
    if (z.s_end < z.s_begin) throw std::invalid_argument("[mpcb::builder] observation field " + n + "s_end is before s_begin");
    if (z.d_left < z.d_right) throw std::invalid_argument("[mpcb::builder] observation field " + n + "d_left is right of d_right");
  }
  for (std::size_t i = 0; i < o.agents.size(); ++i) {
    const AgentObservation& a = o.agents[i];
    const std::string n = "agents[" + std::to_string(i) + "] (id " + std::to_string(a.id) + ").";
    require_finite(a.s, n + "s");
    require_finite(a.d, n + "d");
    require_finite(a.vs, n + "vs");
    require_finite(a.vd, n + "vd");
    require_finite(a.heading, n + "heading");
    require_finite(a.length, n + "length");
    require_finite(a.width, n + "width");
    for (std::size_t j = 0; j < i; ++j) {
      if (o.agents[j].id == a.id) {
        throw std::invalid_argument("[mpcb::builder] observation has agent id " +
                                    std::to_string(a.id) + " twice");
      }
    }
  }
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

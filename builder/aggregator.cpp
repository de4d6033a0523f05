#include "builder/aggregator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpcb::builder {

namespace {

std::invalid_argument error(const std::string& what) {
  return std::invalid_argument("[mpcb::builder::Aggregator] " + what);
}

void require_finite(double v, const std::string& name) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("[mpcb::builder] observation field " + name + " is not finite");
  }
}

enum class SafetyKind { kParallel, kCrossing, kPedestrian };

int find_agent(const Observation& obs, int id) {
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    if (obs.agents[i].id == id) return static_cast<int>(i);
  }
  return -1;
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

Aggregator::Aggregator(AggregatorSettings settings) : settings_(settings) { settings_.validate(); }

void Aggregator::select(const Observation& obs, const TaskCommand& task, PrimitiveSet& out) {
  out.requests.clear();
  out.slots.clear();
  auto add = [&](const char* type, int slot, const std::string& reads) {
    out.requests.emplace_back();
    PrimitiveRequest& r = out.requests.back();
    r.type = type;
    r.slot = slot;
    r.reads_block = reads;
  };

  // Ego model by measured speed, with hysteresis.
  const double v = obs.ego.v;
  if (kinematic_ && v > settings_.kbm_max_speed + settings_.hysteresis) kinematic_ = false;
  if (!kinematic_ && v <= settings_.kbm_max_speed - settings_.hysteresis) kinematic_ = true;
  add(kinematic_ ? "KBM" : "DBM", -1, {});

  // Safety candidates: within range, classified, nearest first; the lead always considered.
  const int lead = task.longitudinal == LongitudinalTask::kAdaptiveCruise ? find_agent(obs, task.lead_id) : -1;
  if (task.longitudinal == LongitudinalTask::kAdaptiveCruise && lead < 0) {
    throw error("the task follows lead vehicle " + std::to_string(task.lead_id) + ", which is not observed");
  }
  if (lead >= 0 && obs.agents[static_cast<std::size_t>(lead)].kind != AgentKind::kVehicle) {
    throw error("the task follows agent " + std::to_string(task.lead_id) + ", which is not a vehicle");
  }
  int avoided = -1;
  if (task.lateral == LateralTask::kAvoid) {
    avoided = find_agent(obs, task.avoid_id);
    if (avoided < 0) throw error("the task avoids obstacle " + std::to_string(task.avoid_id) + ", which is not observed");
  }
  if (!std::isfinite(task.d_ref) || !std::isfinite(task.v_ref) || !std::isfinite(task.gap) ||
      !std::isfinite(task.s_stop)) {
    throw error("a task command parameter is not finite");
  }

  auto kind_of = [&](const AgentObservation& a) {
    if (a.kind == AgentKind::kPedestrian) return SafetyKind::kPedestrian;
    if (a.kind == AgentKind::kVehicle && std::cos(a.heading) < std::cos(settings_.crossing_heading)) {
      return SafetyKind::kCrossing;
    }
    return SafetyKind::kParallel;
  };
  candidates_.clear();
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    const AgentObservation& a = obs.agents[i];
    if (static_cast<int>(i) == avoided) continue;  // the Avoid primitive handles it
    const double dist = std::hypot(a.s - obs.ego.s, a.d - obs.ego.d);
    if (static_cast<int>(i) == lead) {
      candidates_.emplace_back(-1.0, static_cast<int>(i));  // first, whatever its distance
    } else if (dist <= settings_.consider_distance) {
      candidates_.emplace_back(dist, static_cast<int>(i));
    }
  }
  std::sort(candidates_.begin(), candidates_.end());

  // Slots per kind, nearest first, up to the caps.
  int counts[3] = {0, 0, 0};
  const int caps[3] = {settings_.max_parallel, settings_.max_crossing, settings_.max_pedestrians};
  static const char* const kTypes[3] = {"PV", "CV", "PED"};
  static const char* const kPrefixes[3] = {"pv/", "cv/", "ped/"};
  std::string lead_block;
  for (const auto& [dist, index] : candidates_) {
    const AgentObservation& a = obs.agents[static_cast<std::size_t>(index)];
    const int k = static_cast<int>(index == lead ? SafetyKind::kParallel : kind_of(a));
    if (counts[k] >= caps[k] && index != lead) continue;
    out.slots.emplace_back();
    SlotAssignment& s = out.slots.back();
    s.type = kTypes[k];
    s.slot = counts[k];
    s.block = kPrefixes[k];
    s.block += std::to_string(counts[k]);
    s.track_id = a.id;
    s.observation_index = index;
    if (index == lead) lead_block = s.block;
    ++counts[k];
  }

  // Lateral task.
  switch (task.lateral) {
    case LateralTask::kLaneKeep:
      merged_ = false;
      add("LK", -1, {});
      break;
    case LateralTask::kAvoid:
      merged_ = false;
      add("Avoid", -1, {});
      break;
    case LateralTask::kLaneChange: {
      // LC keeps its distance to the nearest considered vehicle in the target lane, if any;
      // once the ego has merged, to the nearest one ahead of it (the PV circles alone would let
      // it close up to ≈ 1.3 m behind a slower car).
      if (merged_ && merged_d_ref_ != task.d_ref) merged_ = false;
      if (!merged_ && std::abs(obs.ego.d - task.d_ref) <= settings_.lc_merged_offset) {
        merged_ = true;
        merged_d_ref_ = task.d_ref;
      }
      const SlotAssignment* target = nullptr;
      double best = 1e300;
      for (const SlotAssignment& s : out.slots) {
        if (s.type != "PV") continue;
        const AgentObservation& a = obs.agents[static_cast<std::size_t>(s.observation_index)];
        if (merged_ && a.s <= obs.ego.s) continue;
        const double dist = std::abs(a.s - obs.ego.s);
        if (std::abs(a.d - task.d_ref) < 1.0 && dist < best) {
          best = dist;
          target = &s;
        }
      }
      add("LC", -1, target ? target->block : std::string());
      break;
    }
  }
  // Longitudinal task.
  switch (task.longitudinal) {
    case LongitudinalTask::kConstantSpeed: add("CS", -1, {}); break;
    case LongitudinalTask::kAdaptiveCruise: add("ACC", -1, lead_block); break;
    case LongitudinalTask::kStop: add("Stop", -1, {}); break;
  }
  // Canonical order (PV, CV, PED, each by slot): sets of the same shape share one signature.
  for (int k = 0; k < 3; ++k) {
    for (const SlotAssignment& s : out.slots) {
      if (s.type == kTypes[k]) add(kTypes[k], s.slot, {});
    }
  }
}

}  // namespace mpcb::builder

#include "builder/gap_acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpcb::builder {

void GapAcceptanceSettings::validate() const {
  auto check = [](bool ok, const char* name) {
    if (!ok) {
      throw std::invalid_argument(std::string("[mpcb::builder::GapAcceptanceSettings] ") + name +
                                  " is out of range");
    }
  };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  check(std::isfinite(go_acceleration) && go_acceleration > 0.0, "go_acceleration");
  check(non_negative(time_before), "time_before");
  check(non_negative(time_after), "time_after");
  check(non_negative(release_extra), "release_extra");
  check(std::isfinite(max_deceleration) && max_deceleration > 0.0, "max_deceleration");
  check(non_negative(stop_margin), "stop_margin");
  check(non_negative(join_gap), "join_gap");
}

GapAcceptance::GapAcceptance(GapAcceptanceSettings settings, double cg_to_front)
    : settings_(settings), cg_to_front_(cg_to_front) {
  settings_.validate();
}

double GapAcceptance::time_to_cover(double distance, double v0, double v_ref) const {
  if (distance <= 0.0) return 0.0;
  const double a = settings_.go_acceleration;
  v0 = std::max(v0, 0.0);
  if (v0 >= v_ref) return distance / std::max(v_ref, 1e-3);  // slowing to v_ref: v_ref bounds it
  const double t_acc = (v_ref - v0) / a;
  const double d_acc = 0.5 * (v0 + v_ref) * t_acc;
  if (distance <= d_acc) return (std::sqrt(v0 * v0 + 2.0 * a * distance) - v0) / a;
  return t_acc + (distance - d_acc) / v_ref;
}

const TaskCommand& GapAcceptance::apply(const Observation& obs, const TaskCommand& task) {
  effective_ = task;
  if (!settings_.enabled || obs.conflict_zones.empty() ||
      task.longitudinal == LongitudinalTask::kStop) {
    yielding_ = false;
    return effective_;
  }
  // The first group of zones the ego has not left: zones joined while there is no room between.
  const double s = obs.ego.s;
  double s_enter = 0.0, s_exit = -1e300;
  bool found = false;
  std::size_t first = 0, last = 0;
  std::vector<std::size_t>& order = order_;
  order.resize(obs.conflict_zones.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return obs.conflict_zones[a].s_enter < obs.conflict_zones[b].s_enter;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const ConflictZone& z = obs.conflict_zones[order[k]];
    if (found && z.s_enter > s_exit + settings_.join_gap) break;
    if (!found && z.s_exit <= s) continue;
    if (!found) {
      found = true;
      first = k;
      s_enter = z.s_enter;
    }
    last = k;
    s_exit = std::max(s_exit, z.s_exit);
  }
  const double s_wait = s_enter - settings_.stop_margin;
  const double v = std::max(obs.ego.v, 0.0);
  // Committed: past the waiting point, or (not yet yielding) unable to stop before it.
  const bool committed =
      !found || s > s_wait ||
      (!yielding_ && v * v > 2.0 * settings_.max_deceleration * (s_wait - s));
  if (committed) {
    yielding_ = false;
    return effective_;
  }
  const double v_go = task.longitudinal == LongitudinalTask::kConstantSpeed ? task.v_ref : std::max(v, 1.0);
  const double scale = yielding_ ? 1.0 + settings_.release_extra : 1.0;
  const double before = scale * settings_.time_before, after = scale * settings_.time_after;
  bool conflict = v_go <= 0.0;
  for (std::size_t k = first; k <= last && !conflict; ++k) {
    const ConflictZone& z = obs.conflict_zones[order[k]];
    const double t_in = time_to_cover(z.s_enter - s, v, v_go) - before;
    const double t_out = time_to_cover(z.s_exit - s, v, v_go) + after;
    for (const ConflictZone::Occupancy& o : z.occupancy) {
      if (o.t_from < t_out && o.t_to > t_in) {
        conflict = true;
        break;
      }
    }
  }
  yielding_ = conflict;
  if (yielding_) {
    effective_.longitudinal = LongitudinalTask::kStop;
    effective_.s_stop = s_wait + cg_to_front_;
  }
  return effective_;
}

}  // namespace mpcb::builder

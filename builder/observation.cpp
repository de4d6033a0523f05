#include "builder/observation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpcb::builder {

namespace {

void require_finite(double v, const std::string& name) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("[mpcb::builder] observation field " + name + " is not finite");
  }
}

/// hi ≥ lo, or an error naming hi's field: "observation field <name> <what>".
void require_not_before(double hi, double lo, const std::string& name, const char* what) {
  if (hi < lo) throw std::invalid_argument("[mpcb::builder] observation field " + name + " " + what);
}

}  // namespace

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
  require_finite(o.road_friction, "road_friction");
  if (o.road_friction < 0.0) {
    throw std::invalid_argument("[mpcb::builder] observation field road_friction is negative (0: unknown)");
  }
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
    require_not_before(z.s_exit, z.s_enter, n + "s_exit", "is before s_enter");
    for (std::size_t j = 0; j < z.occupancy.size(); ++j) {
      const ConflictZone::Occupancy& c = z.occupancy[j];
      const std::string m = n + "occupancy[" + std::to_string(j) + "].";
      require_finite(c.t_from, m + "t_from");
      require_finite(c.t_to, m + "t_to");
      require_not_before(c.t_to, c.t_from, m + "t_to", "is before t_from");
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
    require_not_before(z.s_end, z.s_begin, n + "s_end", "is before s_begin");
    require_not_before(z.d_left, z.d_right, n + "d_left", "is right of d_right");
  }
  for (std::size_t i = 0; i < o.agents.size(); ++i) {
    const AgentObservation& a = o.agents[i];
    const std::string n = "agents[" + std::to_string(i) + "] (id " + std::to_string(a.id) + ").";
    require_finite(a.s, n + "s");
    require_finite(a.d, n + "d");
    require_finite(a.vs, n + "vs");
    require_finite(a.vd, n + "vd");
    require_finite(a.acceleration, n + "acceleration");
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

}  // namespace mpcb::builder

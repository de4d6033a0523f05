#pragma once
/// The longitudinal acceleration the road allows: with a known friction μ̂ the tyres transmit at
/// most μ̂ g along the road, so a plan (or a fallback) that brakes harder than that predicts a
/// stop the vehicle cannot make (it slides, and steering is lost with it). The controller's
/// limits are the configured ones cut to ±μ̂ g.

#include <algorithm>

#include "builder/observation.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder {

inline constexpr double kGravity = 9.81;  ///< [m/s²]

/// μ̂ g [m/s²]: the grip of the observed road, or of `assumed_mu` when the observation carries no
/// friction (0).
inline double road_grip(const Observation& observation, double assumed_mu) {
  return (observation.road_friction > 0.0 ? observation.road_friction : assumed_mu) * kGravity;
}

/// [a_min, a_max] for this observation: limits.a_min/a_max, cut to ±μ̂ g when μ̂ is known.
inline std::pair<double, double> acceleration_limits(const primitives::LimitsConfig& limits,
                                                     const Observation& observation) {
  if (observation.road_friction <= 0.0) return {limits.a_min, limits.a_max};
  const double road = observation.road_friction * kGravity;
  return {std::max(limits.a_min, -road), std::min(limits.a_max, road)};
}

}  // namespace mpcb::builder

#pragma once
// A primitive the library does not have, written and registered from user code only: a speed
// limit over a stretch of road (a school zone, road works), with the rule that selects it.
//
//   SpeedZone(k): no block of its own; reads ego.x (arc length s) and ego.v.
//     g = w(s) · (v − v_max) ≤ 0
//     w(s) = σ((s + o_front − s_begin) / ℓ + 3) · σ((s_end − (s − o_rear)) / ℓ + 3)
//   w ≥ 0.95 while any part of the footprint is in the zone and fades to 0 within a few ℓ outside
//   it, so the row is v ≤ v_max inside and vanishes away from the zone (the relaxed barrier is
//   smooth at g = 0); ℓ smooths the zone's edges.
//   Parameters: s_begin, s_end, v_max, written every cycle from the zone the rule picked.
//
//   Rule: every observed zone of kind "speed_limit" whose start is within `lookahead` of the
//   front bumper and whose end the rear bumper has not passed, nearest first, at most
//   `max_zones`: one SpeedZone(k) request each.
#include <string>
#include <vector>

#include "builder/mpc_builder.hpp"

namespace speed_zone {

struct Settings {
  std::string kind = "speed_limit";  ///< the zones this primitive serves
  double lookahead = 40.0;           ///< [m] from the front bumper to the zone's start
  int max_zones = 2;
  double edge_width = 1.0;           ///< ℓ [m]
};

/// Registers the SpeedZone type in the builder's pool and its rule in the Aggregator.
void register_speed_zone(mpcb::builder::MpcBuilder& builder, const Settings& settings = {});

/// The rule alone, for tests: which zones it selects for an ego at `s` (indices into the
/// observation's zones, in slot order).
std::vector<int> selected_zones(const mpcb::builder::Observation& observation, const Settings& settings,
                                double cg_to_front, double cg_to_rear);

}  // namespace speed_zone

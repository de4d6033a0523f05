#pragma once
/// The side of the road traffic keeps to (CommonRoad never stores it; ../shared/COMMONROAD.md §8):
/// from the map, where opposite-direction neighbours are: on the left of a lanelet in
/// right-hand traffic, on its right in left-hand traffic; where the map has no opposite
/// neighbours (or as many on either side), from the country code of the benchmark id
/// (commonroad-io's list of left-hand-traffic countries). And the mirror image of a scenario
/// (y → −y), which swaps the side: for testing that both sides drive alike.

#include <string>

#include "commonroad/cr_scenario.hpp"

namespace mpcb::commonroad {

enum class TrafficSide { kRight, kLeft };
const char* to_string(TrafficSide side);

TrafficSide traffic_side(const Scenario& scenario);

/// The scenario reflected in the x axis: y and every orientation negated, left and right bounds
/// and neighbours swapped (bounds stay in the driving direction), shapes reflected.
Scenario mirrored(const Scenario& scenario);

}  // namespace mpcb::commonroad

#pragma once
/// The ego's reference path along a route, smooth enough for the Frenet primitives on real map
/// centre lines (2–20 vertices per lanelet, kinks at the joints, lanes whose vertices do not line
/// up): the route's centre line (with a smoothstep blend from one lane's centre into the
/// neighbour's along a lane change) is resampled every `spacing` metres, smoothed by repeated
/// moving averages over ±`half_window` metres (end points kept), and fitted with the G1 arc
/// spline of sim/road/reference_path.hpp at `tolerance`.

#include <memory>

#include "commonroad/route.hpp"
#include "sim/road/reference_path.hpp"
#include "sim/road/scenario_road.hpp"

namespace mpcb::commonroad {

struct ReferenceLineSettings {
  double spacing = 1.0;       ///< [m]
  double half_window = 6.0;   ///< [m]
  int passes = 4;
  double tolerance = 0.05;    ///< [m] of the arc-spline fit
};

/// The route's centre line, before smoothing: the predecessor of the first lanelet (that turns
/// least) is put in front, so that the path starts behind the ego.
Polyline route_centre_line(const Scenario& scenario, const Route& route);
/// Resampled every `spacing` metres and smoothed (see above).
Polyline smooth(const Polyline& line, const ReferenceLineSettings& settings);

/// The simulator's road for a CommonRoad drive: the whole lanelet map, its drivable area, the
/// reference path along `route` and the chain of its lanelets with their start arc lengths.
std::shared_ptr<sim::ScenarioRoad> make_ego_road(const Scenario& scenario, const Route& route,
                                                 const ReferenceLineSettings& settings = {});

}  // namespace mpcb::commonroad

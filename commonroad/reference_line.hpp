#pragma once
/// The ego's reference path along a route, smooth enough for the Frenet primitives on real map
/// centre lines (2–20 vertices per lanelet, kinks at the joints, lanes whose vertices do not line
/// up): the route's centre line (with a smoothstep blend from one lane's centre into the
/// neighbour's along a lane change) is resampled every `spacing` metres and smoothed by repeated
/// moving averages over ±`half_window` metres (end points kept). The path is then a G1 arc spline
/// with few, long segments: the MPC's model sees only the next 8 curvature segments
/// (primitives/detail/math.hpp), so a spline through every vertex would leave it blind beyond a
/// few metres. Each arc is as long as it can be (at most `max_segment`) while every point of the
/// smoothed line it spans lies within `position_tolerance` of it; its curvature turns the heading
/// onto the smoothed tangent at its end, plus half the curvature that would bring its end onto
/// the line: heading and position errors are corrected at every joint.

#include <memory>

#include "commonroad/route.hpp"
#include "sim/road/reference_path.hpp"
#include "sim/road/scenario_road.hpp"

namespace mpcb::commonroad {

struct ReferenceLineSettings {
  double spacing = 1.0;       ///< [m]
  double half_window = 6.0;   ///< [m]
  int passes = 4;
  double position_tolerance = 0.05;   ///< [m]
  double max_segment = 40.0;          ///< [m]
};

/// The route's centre line, before smoothing: the predecessor of the first lanelet (that turns
/// least) is put in front, so that the path starts behind the ego.
Polyline route_centre_line(const Scenario& scenario, const Route& route);
/// Resampled every `spacing` metres and smoothed (see above).
Polyline smooth(const Polyline& line, const ReferenceLineSettings& settings);
/// The arc spline along a smoothed line (see above).
sim::ReferencePath arc_spline(const Polyline& smoothed, const ReferenceLineSettings& settings);

/// The simulator's road for a CommonRoad drive: the whole lanelet map, its drivable area, the
/// reference path along `route` and the chain of its lanelets with their start arc lengths.
std::shared_ptr<sim::ScenarioRoad> make_ego_road(const Scenario& scenario, const Route& route,
                                                 const ReferenceLineSettings& settings = {});

}  // namespace mpcb::commonroad

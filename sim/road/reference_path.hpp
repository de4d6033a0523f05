#pragma once
/// A reference path (a lane centre line or a route through lanelets) as a G1 arc spline: a chain
/// of segments of constant curvature (straight lines and circular arcs), each starting where the
/// previous ends with the previous end heading. Arc length, heading and curvature are exact on
/// this representation, so a circular turn (TI: radius 5.25 m) is represented without error.
///
/// The spline is fitted to a centre polyline (`fit`): starting with the tangent of the circle
/// through the first three vertices, each segment is the arc tangent to the current heading that
/// reaches the farthest vertex such that every vertex in between lies within `tolerance` of it.
/// Vertices sampled from lines and arcs (our scenario maps) give back those lines and arcs;
/// any other polyline is interpolated by a G1 arc spline through all its vertices.
///
/// Beyond its ends the path is extended along the end tangents (straight), so that agents before
/// its start or after its end still have Frenet coordinates.

#include <vector>

#include "builder/observation.hpp"
#include "sim/road/geometry.hpp"
#include "sim/road/lanelet.hpp"

namespace mpcb::sim {

/// One segment of constant curvature κ (0: straight), from `start` with heading `yaw0`.
struct PathSegment {
  double s0 = 0.0;      ///< arc length at the segment's start
  double length = 0.0;
  Vec2 start = Vec2::Zero();
  double yaw0 = 0.0;
  double kappa = 0.0;   ///< positive: turning left (counter-clockwise)

  Vec2 point(double u) const;  ///< position at local arc length u (any u: the circle/line continues)
  double yaw(double u) const { return yaw0 + kappa * u; }
};

/// The nearest point of the path to a query point.
struct PathProjection {
  double s = 0.0;  ///< arc length (may be < 0 or > length on the straight extensions)
  double d = 0.0;  ///< signed lateral offset, positive to the left
  double distance = 0.0;
};

class ReferencePath {
 public:
  ReferencePath() = default;
  /// Directly from segments (each must start at the previous end: checked).
  explicit ReferencePath(std::vector<PathSegment> segments);

  /// Fits a G1 arc spline to `points` (at least 2, distinct consecutive points).
  static ReferencePath fit(const Polyline& points, double tolerance = 1e-6);
  /// The centre line of a chain of lanelets, fitted.
  static ReferencePath from_lanelets(const LaneletMap& map, const std::vector<int>& chain,
                                     double tolerance = 1e-6);

  double length() const;
  const std::vector<PathSegment>& segments() const { return segments_; }

  Vec2 point(double s) const;
  double yaw(double s) const;
  /// Curvature at s (right-continuous at segment joints; 0 on the extensions).
  double curvature(double s) const;
  Vec2 tangent(double s) const { return heading_vector(yaw(s)); }
  Vec2 normal(double s) const;  ///< left normal

  /// Global nearest point (all segments and both straight extensions).
  PathProjection project(const Vec2& p) const;

  /// κ(s) as the builder's piecewise-constant profile (consecutive equal curvatures merged).
  builder::CurvatureProfile curvature_profile() const;

  /// Points every `ds` metres (and the end point), for logs and plots.
  Polyline sample(double ds) const;

 private:
  /// Index of the segment holding s, or -1 before the start / size() after the end.
  int locate(double s) const;
  std::vector<PathSegment> segments_;
};

}  // namespace mpcb::sim

#pragma once
/// Plane geometry shared by the simulator: 2-D vectors, footprints (oriented rectangles and
/// circles) and simple polygons. World frame: X east, Y north, angles counter-clockwise from X.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace mpcb::sim {

using Vec2 = Eigen::Vector2d;

/// Unit vector of heading `yaw`.
inline Vec2 heading_vector(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
/// The 2-D cross product a × b (z component).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// `angle` wrapped to (−π, π].
double wrap_angle(double angle);

/// An oriented rectangle: centre, heading of its length axis, full length and width.
struct OrientedBox {
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  double length = 0.0;
  double width = 0.0;

  /// Corners counter-clockwise, starting at front left.
  std::array<Vec2, 4> corners() const;
};

struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
};

/// A simple polygon, vertices in order (either orientation), implicitly closed.
struct Polygon {
  std::vector<Vec2> vertices;
};

/// Whether `p` lies inside `poly` or within `tolerance` of its boundary.
bool contains(const Polygon& poly, const Vec2& p, double tolerance = 1e-9);

/// Distance from `p` to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace mpcb::sim

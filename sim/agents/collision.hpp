#pragma once
/// Exact overlap tests between footprints. Two footprints *overlap* when their interiors
/// intersect: shapes that only touch (distance exactly 0, up to `kTouchTolerance`) do not.

#include "sim/road/geometry.hpp"

namespace mpcb::sim {

/// Penetration below this [m] counts as touching, not overlapping.
inline constexpr double kTouchTolerance = 1e-9;

/// Separating axis test: two convex rectangles are disjoint iff their projections onto one of
/// the four edge normals are disjoint. Returns the smallest overlap of the projections over
/// those axes (> 0: the interiors intersect, ≤ 0: separated or touching).
double penetration(const OrientedBox& a, const OrientedBox& b);
/// Depth of the circle into the rectangle: radius − distance from the centre to the rectangle
/// (the distance is 0 for a centre inside; then the depth adds how deep the centre is).
double penetration(const OrientedBox& a, const Circle& c);
/// radius_a + radius_b − distance of the centres.
double penetration(const Circle& a, const Circle& b);

inline bool overlaps(const OrientedBox& a, const OrientedBox& b) {
  return penetration(a, b) > kTouchTolerance;
}
inline bool overlaps(const OrientedBox& a, const Circle& c) {
  return penetration(a, c) > kTouchTolerance;
}
inline bool overlaps(const Circle& c, const OrientedBox& a) { return overlaps(a, c); }
inline bool overlaps(const Circle& a, const Circle& b) {
  return penetration(a, b) > kTouchTolerance;
}

}  // namespace mpcb::sim

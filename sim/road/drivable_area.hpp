#pragma once
/// The drivable area: the union of the road surfaces of all lanelets and of the map's extra areas
/// (the junction box), and the test that a footprint stays inside it.
///
/// A convex footprint is inside the union when its whole boundary is: each edge is split at every
/// crossing with a boundary edge of any surface, and the midpoint of every piece (and every
/// corner) must lie inside some surface (boundaries included, so a footprint may straddle the
/// line between two adjacent lanelets). What this does not see is a hole of the union lying
/// entirely within the footprint; road maps have none smaller than a car.

#include <vector>

#include "sim/road/geometry.hpp"
#include "sim/road/lanelet.hpp"

namespace mpcb::sim {

class DrivableArea {
 public:
  DrivableArea() = default;
  explicit DrivableArea(const LaneletMap& map);
  explicit DrivableArea(std::vector<Polygon> surfaces);

  bool contains(const Vec2& p) const;
  bool contains(const OrientedBox& footprint) const;
  const std::vector<Polygon>& surfaces() const { return surfaces_; }

 private:
  struct Box {
    Vec2 lo, hi;
  };
  std::vector<Polygon> surfaces_;
  std::vector<Box> bounds_;  ///< axis-aligned bounds of each surface, to skip far ones
  void compute_bounds();
};

}  // namespace mpcb::sim

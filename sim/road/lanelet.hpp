#pragma once
/// The road model, as maps are stored in this field (CommonRoad, Lanelet2): a lanelet is a piece
/// of one lane bounded by a left and a right boundary polyline, both running in the driving
/// direction; lanelets are linked to their successors (longitudinally) and to their left and right
/// neighbours (laterally, in the same or in the opposite direction). Extra drivable areas that are
/// not lanes (the junction box of an intersection) are stored as polygons beside the lanelets.

#include <optional>
#include <string>
#include <vector>

#include "sim/road/geometry.hpp"

namespace mpcb::sim {

using Polyline = std::vector<Vec2>;

/// A lateral neighbour: the lanelet id and whether it runs in the same direction.
struct Neighbour {
  int id = -1;
  bool same_direction = true;
};

struct Lanelet {
  int id = -1;
  Polyline left;   ///< left boundary, in the driving direction
  Polyline right;  ///< right boundary, same number of vertices as `left`
  std::vector<int> successors;
  std::vector<int> predecessors;
  std::optional<Neighbour> left_neighbour;
  std::optional<Neighbour> right_neighbour;

  /// Centre line: the midpoints of corresponding boundary vertices (the two boundaries are
  /// sampled pairwise, as in CommonRoad).
  Polyline centre_line() const;
  /// The road surface of this lanelet: left boundary forward, right boundary backward.
  Polygon surface() const;
};

class LaneletMap {
 public:
  /// Adds a lanelet; throws std::invalid_argument on a duplicate id or malformed boundaries.
  void add(Lanelet lanelet);
  /// Adds a drivable area that is not a lane (e.g. a junction box).
  void add_area(std::string name, Polygon area);
  /// Fills in predecessors from successors and checks that every link names a lanelet.
  void finalise();

  const Lanelet& get(int id) const;
  bool has(int id) const;
  const std::vector<Lanelet>& lanelets() const { return lanelets_; }
  const std::vector<std::pair<std::string, Polygon>>& areas() const { return areas_; }

  /// Centre line of the chain of lanelets `ids` (each the successor of the previous), joined
  /// without repeating shared vertices. Throws if the chain is not linked.
  Polyline chain_centre_line(const std::vector<int>& ids) const;

  /// Distances from `p` to the outer boundaries of the road lanelet `id` is part of: the left
  /// (right) boundary of the farthest lanelet reached through left (right) neighbour links,
  /// crossing to lanes of the opposite direction too (the road surface, not only the lane).
  /// Returns {left distance, right distance}.
  std::pair<double, double> lateral_extent(int id, const Vec2& p) const;

 private:
  std::vector<Lanelet> lanelets_;
  std::vector<std::pair<std::string, Polygon>> areas_;
};

}  // namespace mpcb::sim

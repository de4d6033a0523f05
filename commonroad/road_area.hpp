#pragma once
/// Polygon work on a CommonRoad map with Boost.Geometry: lanelet polygons (right bound + reversed
/// left bound, as commonroad-io builds them), the road as the union of all of them, whether a
/// point lies in a set of lanelets, whether a footprint stays on the road, and shapes placed in
/// the world (obstacle occupancies, goal regions) and their intersection with the ego.

// Boost 1.74's rescale policy trips GCC's -Wmaybe-uninitialized inside Boost's own headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/index/rtree.hpp>
#pragma GCC diagnostic pop

#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "sim/road/geometry.hpp"

namespace mpcb::commonroad {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed
using BMultiPolygon = bg::model::multi_polygon<BPolygon>;
using BBox = bg::model::box<BPoint>;

/// A ring of points as a corrected Boost polygon.
BPolygon make_polygon(const Polyline& ring);
BPolygon lanelet_polygon(const CrLanelet& lanelet);
BPolygon box_polygon(const sim::OrientedBox& box);
/// `shape` (in its own frame) rotated by `yaw` and moved to `position`; circles become 32-gons.
BMultiPolygon place_shape(const Shape& shape, const Vec2& position, double yaw);

/// The road surface: every lanelet of the map (all types, both directions), indexed.
class RoadArea {
 public:
  explicit RoadArea(const Scenario& scenario);

  /// Ids of every lanelet whose polygon holds `p` (boundary included); several where lanelets
  /// overlap (intersections).
  std::vector<int> lanelets_at(const Vec2& p) const;
  /// Whether the footprint's outline lies in the union of the lanelets: its corners and points
  /// every `spacing` metres along its edges are each covered by some lanelet polygon (boundary
  /// included). A departure narrower than the spacing can pass unseen; gaps between lanelets
  /// lying inside the footprint do not count (CommonRoad's boundary band runs along the road's
  /// outer bounds, not between adjacent lanelets). Point-in-polygon tests only: Boost 1.74's
  /// polygon difference is not robust on lanelets that share edges (it returned 0 and 6.4 m²
  /// outside for positions 5 mm apart in USA_Peach).
  bool contains(const sim::OrientedBox& footprint, double spacing = 0.05) const;
  /// The length of the footprint's outline outside every lanelet [m] (to the spacing).
  double outside_length(const sim::OrientedBox& footprint, double spacing = 0.05) const;
  const BPolygon& polygon(int lanelet_id) const;

 private:
  std::vector<int> ids_;
  std::vector<BPolygon> polygons_;
  bg::index::rtree<std::pair<BBox, std::size_t>, bg::index::quadratic<16>> index_;
};

}  // namespace mpcb::commonroad

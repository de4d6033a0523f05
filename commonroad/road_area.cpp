#include "commonroad/road_area.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mpcb::commonroad {

BPolygon make_polygon(const Polyline& ring) {
  BPolygon poly;
  for (const Vec2& p : ring) bg::append(poly.outer(), BPoint(p.x(), p.y()));
  bg::correct(poly);  // closes the ring and orients it as Boost expects
  return poly;
}

BPolygon lanelet_polygon(const CrLanelet& l) {
  Polyline ring = l.right;
  ring.insert(ring.end(), l.left.rbegin(), l.left.rend());
  return make_polygon(ring);
}

BPolygon box_polygon(const sim::OrientedBox& box) {
  const auto c = box.corners();
  return make_polygon(Polyline(c.begin(), c.end()));
}

BMultiPolygon place_shape(const Shape& shape, const Vec2& position, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto place = [&](const Vec2& local) { return Vec2(position.x() + c * local.x() - s * local.y(), position.y() + s * local.x() + c * local.y()); };
  BMultiPolygon out;
  for (const ShapeElement& e : shape) {
    Polyline ring;
    switch (e.kind) {
      case ShapeElement::Kind::kRectangle: {
        const sim::OrientedBox b{e.center, e.orientation, e.length, e.width};
        for (const Vec2& p : b.corners()) ring.push_back(place(p));
        break;
      }
      case ShapeElement::Kind::kCircle:
        for (int k = 0; k < 32; ++k) {
          const double a = 2.0 * std::numbers::pi * k / 32.0;
          ring.push_back(place(e.center + e.radius * sim::heading_vector(a)));
        }
        break;
      case ShapeElement::Kind::kPolygon:
        for (const Vec2& p : e.vertices) ring.push_back(place(p));
        break;
    }
    out.push_back(make_polygon(ring));
  }
  return out;
}

RoadArea::RoadArea(const Scenario& sc) {
  for (const CrLanelet& l : sc.lanelets) {
    ids_.push_back(l.id);
    polygons_.push_back(lanelet_polygon(l));
    BBox b;
    bg::envelope(polygons_.back(), b);
    index_.insert({b, polygons_.size() - 1});
  }
}

std::vector<int> RoadArea::lanelets_at(const Vec2& p) const {
  const BPoint q(p.x(), p.y());
  std::vector<std::pair<BBox, std::size_t>> near;
  index_.query(bg::index::intersects(q), std::back_inserter(near));
  std::vector<int> out;
  for (const auto& [box, i] : near) {
    if (bg::covered_by(q, polygons_[i])) out.push_back(ids_[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool RoadArea::contains(const sim::OrientedBox& footprint, double spacing) const {
  return outside_length(footprint, spacing) == 0.0;
}

double RoadArea::outside_length(const sim::OrientedBox& footprint, double spacing) const {
  const BPolygon box = box_polygon(footprint);
  BBox b;
  bg::envelope(box, b);
  std::vector<std::pair<BBox, std::size_t>> near;
  index_.query(bg::index::intersects(b), std::back_inserter(near));
  auto covered = [&](const Vec2& p) {
    const BPoint q(p.x(), p.y());
    for (const auto& [nb, i] : near) {
      if (bg::covered_by(q, nb) && bg::covered_by(q, polygons_[i])) return true;
    }
    return false;
  };
  const auto c = footprint.corners();
  double outside = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 a = c[k], e = c[(k + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((e - a).norm() / spacing)));
    for (int i = 0; i < n; ++i) {
      if (!covered(a + (static_cast<double>(i) / n) * (e - a))) outside += (e - a).norm() / n;
    }
  }
  return outside;
}

const BPolygon& RoadArea::polygon(int lanelet_id) const {
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (ids_[i] == lanelet_id) return polygons_[i];
  }
  throw std::out_of_range("no lanelet " + std::to_string(lanelet_id));
}

}  // namespace mpcb::commonroad

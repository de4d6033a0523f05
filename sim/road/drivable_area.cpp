#include "sim/road/drivable_area.hpp"

#include <algorithm>

namespace mpcb::sim {

namespace {
constexpr double kBoundaryTolerance = 1e-7;  ///< [m] points this close to a surface are on it
}

DrivableArea::DrivableArea(const LaneletMap& map) {
  for (const Lanelet& l : map.lanelets()) surfaces_.push_back(l.surface());
  for (const auto& [name, area] : map.areas()) surfaces_.push_back(area);
  compute_bounds();
}

DrivableArea::DrivableArea(std::vector<Polygon> surfaces) : surfaces_(std::move(surfaces)) {
  compute_bounds();
}

void DrivableArea::compute_bounds() {
  bounds_.clear();
  for (const Polygon& p : surfaces_) {
    Box b{p.vertices.front(), p.vertices.front()};
    for (const Vec2& v : p.vertices) {
      b.lo = b.lo.cwiseMin(v);
      b.hi = b.hi.cwiseMax(v);
    }
    bounds_.push_back(b);
  }
}

bool DrivableArea::contains(const Vec2& p) const {
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const Box& b = bounds_[i];
    if ((p.array() < b.lo.array() - kBoundaryTolerance).any() ||
        (p.array() > b.hi.array() + kBoundaryTolerance).any()) {
      continue;
    }
    if (sim::contains(surfaces_[i], p, kBoundaryTolerance)) return true;
  }
  return false;
}

bool DrivableArea::contains(const OrientedBox& footprint) const {
  const auto corners = footprint.corners();
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) {
    if (!contains(c)) return false;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  std::vector<double> cuts;
  for (int e = 0; e < 4; ++e) {
    const Vec2 a = corners[e], b = corners[(e + 1) % 4];
    const Vec2 ab = b - a;
    cuts.assign({0.0, 1.0});
    for (std::size_t i = 0; i < surfaces_.size(); ++i) {
      const Box& bb = bounds_[i];
      if ((hi.array() < bb.lo.array()).any() || (lo.array() > bb.hi.array()).any()) continue;
      const auto& v = surfaces_[i].vertices;
      for (std::size_t k = 0, j = v.size() - 1; k < v.size(); j = k++) {
        const Vec2 cd = v[k] - v[j];
        const double den = cross(ab, cd);
        if (std::abs(den) < 1e-15) continue;  // parallel: the midpoint tests decide
        const Vec2 ac = v[j] - a;
        const double t = cross(ac, cd) / den;
        const double u = cross(ac, ab) / den;
        if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 1; k < cuts.size(); ++k) {
      if (cuts[k] - cuts[k - 1] < 1e-12) continue;
      if (!contains(Vec2(a + 0.5 * (cuts[k] + cuts[k - 1]) * ab))) return false;
    }
  }
  return true;
}

}  // namespace mpcb::sim

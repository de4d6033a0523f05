#include "sim/road/geometry.hpp"

#include <algorithm>
#include <numbers>

namespace mpcb::sim {

double wrap_angle(double angle) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 t = heading_vector(yaw);
  const Vec2 n(-t.y(), t.x());
  const Vec2 hl = 0.5 * length * t;
  const Vec2 hw = 0.5 * width * n;
  return {centre + hl + hw, centre - hl + hw, centre - hl - hw, centre + hl - hw};
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool contains(const Polygon& poly, const Vec2& p, double tolerance) {
  const auto& v = poly.vertices;
  const std::size_t n = v.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    if (distance_to_segment(p, v[j], v[i]) <= tolerance) return true;
    const bool crosses = (v[i].y() > p.y()) != (v[j].y() > p.y());
    if (crosses) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace mpcb::sim

#include "sim/agents/collision.hpp"

#include <algorithm>
#include <limits>

namespace mpcb::sim {

namespace {
/// Half extent of `box` projected on the unit axis `axis`.
double projected_radius(const OrientedBox& box, const Vec2& axis) {
  const Vec2 t = heading_vector(box.yaw);
  const Vec2 n(-t.y(), t.x());
  return 0.5 * box.length * std::abs(t.dot(axis)) + 0.5 * box.width * std::abs(n.dot(axis));
}
}  // namespace

double penetration(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 ta = heading_vector(a.yaw), tb = heading_vector(b.yaw);
  const std::array<Vec2, 4> axes = {ta, Vec2(-ta.y(), ta.x()), tb, Vec2(-tb.y(), tb.x())};
  const Vec2 d = b.centre - a.centre;
  double smallest = std::numeric_limits<double>::infinity();
  for (const Vec2& axis : axes) {
    const double overlap =
        projected_radius(a, axis) + projected_radius(b, axis) - std::abs(d.dot(axis));
    smallest = std::min(smallest, overlap);
  }
  return smallest;
}

double penetration(const OrientedBox& a, const Circle& c) {
  // Circle centre in the rectangle's frame.
  const Vec2 t = heading_vector(a.yaw);
  const Vec2 rel = c.centre - a.centre;
  const Vec2 local(rel.dot(t), rel.dot(Vec2(-t.y(), t.x())));
  const double hx = 0.5 * a.length, hy = 0.5 * a.width;
  const Vec2 q(std::abs(local.x()) - hx, std::abs(local.y()) - hy);  // > 0: outside on that axis
  if (q.x() <= 0.0 && q.y() <= 0.0) return c.radius - std::max(q.x(), q.y());
  const Vec2 outside(std::max(q.x(), 0.0), std::max(q.y(), 0.0));
  return c.radius - outside.norm();
}

double penetration(const Circle& a, const Circle& b) {
  return a.radius + b.radius - (a.centre - b.centre).norm();
}

}  // namespace mpcb::sim

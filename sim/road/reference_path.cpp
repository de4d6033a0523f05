#include "sim/road/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpcb::sim {

namespace {
/// sin(x)/x, accurate near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

/// Local arc length of the point of the (infinite) circle/line of `seg` nearest to p, chosen on
/// the branch closest to the segment's middle.
double nearest_u(const PathSegment& seg, const Vec2& p) {
  const Vec2 t = heading_vector(seg.yaw0);
  if (std::abs(seg.kappa) < 1e-12) return (p - seg.start).dot(t);
  const Vec2 n(-t.y(), t.x());
  const Vec2 centre = seg.start + n / seg.kappa;
  const Vec2 w = p - centre;
  if (w.norm() < 1e-12) return 0.5 * seg.length;  // the centre: every point is equally near
  // Point of the circle at heading θ: centre + (1/κ)(sin θ, −cos θ).
  const double theta = seg.kappa > 0 ? std::atan2(w.x(), -w.y()) : std::atan2(-w.x(), w.y());
  const double mid = seg.yaw0 + 0.5 * seg.kappa * seg.length;
  return 0.5 * seg.length + wrap_angle(theta - mid) / seg.kappa;
}
}  // namespace

Vec2 PathSegment::point(double u) const {
  const double half = 0.5 * kappa * u;  // chord of length u·sinc(κu/2) at heading yaw0 + κu/2
  return start + u * sinc(half) * heading_vector(yaw0 + half);
}

ReferencePath::ReferencePath(std::vector<PathSegment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) throw std::invalid_argument("[mpcb::sim::ReferencePath] no segments");
  double s = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    PathSegment& seg = segments_[i];
    if (!(seg.length > 0.0)) {
      throw std::invalid_argument("[mpcb::sim::ReferencePath] segment " + std::to_string(i) +
                                  " has non-positive length");
    }
    if (i > 0) {
      const PathSegment& prev = segments_[i - 1];
      const Vec2 end = prev.point(prev.length);
      if ((end - seg.start).norm() > 1e-6 ||
          std::abs(wrap_angle(prev.yaw(prev.length) - seg.yaw0)) > 1e-6) {
        throw std::invalid_argument("[mpcb::sim::ReferencePath] segment " + std::to_string(i) +
                                    " does not continue segment " + std::to_string(i - 1) +
                                    " (G1)");
      }
    }
    seg.s0 = s;
    s += seg.length;
  }
}

ReferencePath ReferencePath::fit(const Polyline& pts, double tolerance) {
  if (pts.size() < 2) throw std::invalid_argument("[mpcb::sim::ReferencePath::fit] needs >= 2 points");
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if ((pts[i] - pts[i - 1]).norm() < 1e-9) {
      throw std::invalid_argument("[mpcb::sim::ReferencePath::fit] points " + std::to_string(i - 1) +
                                  " and " + std::to_string(i) + " coincide");
    }
  }
  // Initial heading: the chord pts[0] → pts[1], unless the first three points lie on a circle
  // that a fourth point confirms (or there are only three): then that circle's tangent.
  double yaw = std::atan2((pts[1] - pts[0]).y(), (pts[1] - pts[0]).x());
  auto on_circle = [&](const Vec2& centre_rel, const Vec2& q) {
    return std::abs((q - pts[0] - centre_rel).norm() - centre_rel.norm()) <= tolerance;
  };
  if (pts.size() >= 3) {
    const Vec2 a = pts[1] - pts[0], b = pts[2] - pts[0];
    const double den = 2.0 * cross(a, b);
    if (std::abs(den) > 1e-12 * a.norm() * b.norm()) {
      const Vec2 c((b.y() * a.squaredNorm() - a.y() * b.squaredNorm()) / den,
                   (a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) / den);  // centre − pts[0]
      Vec2 t(c.y(), -c.x());  // perpendicular to the radius
      if (t.dot(a) < 0) t = -t;
      if (pts.size() == 3 || on_circle(c, pts[3])) yaw = std::atan2(t.y(), t.x());
    }
  }
  // The arc from pts[i] with heading `yaw` through pts[j].
  auto arc_to = [&](std::size_t i, std::size_t j, double heading) {
    const Vec2 chord = pts[j] - pts[i];
    const double c = chord.norm();
    const double phi = wrap_angle(std::atan2(chord.y(), chord.x()) - heading);
    PathSegment seg;
    seg.start = pts[i];
    seg.yaw0 = heading;
    seg.length = c / sinc(phi);
    seg.kappa = 2.0 * std::sin(phi) / c;
    return seg;
  };
  auto fits = [&](const PathSegment& seg, std::size_t i, std::size_t j) {
    if (std::abs(seg.kappa * seg.length) > 3.0) return false;  // at most ~170° per segment
    for (std::size_t k = i + 1; k < j; ++k) {
      const double u = std::clamp(nearest_u(seg, pts[k]), 0.0, seg.length);
      if ((seg.point(u) - pts[k]).norm() > tolerance) return false;
    }
    return true;
  };
  std::vector<PathSegment> segments;
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    PathSegment best = arc_to(i, i + 1, yaw);
    std::size_t best_j = i + 1;
    for (std::size_t j = i + 2; j < pts.size(); ++j) {
      PathSegment cand = arc_to(i, j, yaw);
      if (!fits(cand, i, j)) break;
      best = cand;
      best_j = j;
    }
    if (std::abs(best.kappa) * best.length < 1e-12) best.kappa = 0.0;
    segments.push_back(best);
    yaw = best.yaw(best.length);
    i = best_j;
  }
  return ReferencePath(std::move(segments));
}

ReferencePath ReferencePath::from_lanelets(const LaneletMap& map, const std::vector<int>& chain,
                                           double tolerance) {
  return fit(map.chain_centre_line(chain), tolerance);
}

double ReferencePath::length() const {
  return segments_.empty() ? 0.0 : segments_.back().s0 + segments_.back().length;
}

int ReferencePath::locate(double s) const {
  if (s < 0.0) return -1;
  if (s > length()) return static_cast<int>(segments_.size());
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const PathSegment& seg) { return v < seg.s0; });
  return static_cast<int>(std::max<std::ptrdiff_t>(0, it - segments_.begin() - 1));
}

Vec2 ReferencePath::point(double s) const {
  const int k = locate(s);
  if (k < 0) return segments_.front().start + s * heading_vector(segments_.front().yaw0);
  if (k >= static_cast<int>(segments_.size())) {
    const PathSegment& b = segments_.back();
    return b.point(b.length) + (s - length()) * heading_vector(b.yaw(b.length));
  }
  const PathSegment& seg = segments_[k];
  return seg.point(s - seg.s0);
}

double ReferencePath::yaw(double s) const {
  const int k = locate(s);
  if (k < 0) return segments_.front().yaw0;
  if (k >= static_cast<int>(segments_.size())) return segments_.back().yaw(segments_.back().length);
  const PathSegment& seg = segments_[k];
  return seg.yaw(s - seg.s0);
}

double ReferencePath::curvature(double s) const {
  const int k = locate(s);
  if (k < 0 || k >= static_cast<int>(segments_.size())) return 0.0;
  return segments_[k].kappa;
}

Vec2 ReferencePath::normal(double s) const {
  const Vec2 t = tangent(s);
  return {-t.y(), t.x()};
}

PathProjection ReferencePath::project(const Vec2& p) const {
  PathProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(segments_.size());
  for (int k = 0; k < n; ++k) {
    const PathSegment& seg = segments_[k];
    double u = nearest_u(seg, p);
    const double lo = k == 0 ? -std::numeric_limits<double>::infinity() : 0.0;
    const double hi = k == n - 1 ? std::numeric_limits<double>::infinity() : seg.length;
    // Extensions are straight: handle them as lines.
    Vec2 foot;
    double yaw_at;
    if (u < 0.0 && k == 0) {
      const Vec2 t = heading_vector(seg.yaw0);
      u = std::min((p - seg.start).dot(t), 0.0);
      foot = seg.start + u * t;
      yaw_at = seg.yaw0;
    } else if (u > seg.length && k == n - 1) {
      const Vec2 t = heading_vector(seg.yaw(seg.length));
      const Vec2 end = seg.point(seg.length);
      u = seg.length + std::max((p - end).dot(t), 0.0);
      foot = end + (u - seg.length) * t;
      yaw_at = seg.yaw(seg.length);
    } else {
      u = std::clamp(u, lo, hi);
      foot = seg.point(u);
      yaw_at = seg.yaw(u);
    }
    const double dist = (p - foot).norm();
    if (dist < best.distance) {
      const Vec2 t = heading_vector(yaw_at);
      best.distance = dist;
      best.s = seg.s0 + u;
      best.d = cross(t, p - foot);
    }
  }
  return best;
}

builder::CurvatureProfile ReferencePath::curvature_profile() const {
  builder::CurvatureProfile prof;
  for (const PathSegment& seg : segments_) {
    if (!prof.kappa.empty() && prof.kappa.back() == seg.kappa) continue;
    prof.s_start.push_back(seg.s0);
    prof.kappa.push_back(seg.kappa);
  }
  return prof;
}

Polyline ReferencePath::sample(double ds) const {
  Polyline out;
  const double len = length();
  const int n = std::max(1, static_cast<int>(std::ceil(len / ds)));
  for (int i = 0; i <= n; ++i) out.push_back(point(len * i / n));
  return out;
}

}  // namespace mpcb::sim

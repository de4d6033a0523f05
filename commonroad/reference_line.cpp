#include "commonroad/reference_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpcb::commonroad {

namespace {

/// `line` at arc-length fraction u ∈ [0, 1].
Vec2 at_fraction(const Polyline& line, double u) {
  const double total = polyline_length(line);
  double target = std::clamp(u, 0.0, 1.0) * total, s = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double l = (line[i] - line[i - 1]).norm();
    if (s + l >= target && l > 0.0) return line[i - 1] + (target - s) / l * (line[i] - line[i - 1]);
    s += l;
  }
  return line.back();
}

void append(Polyline& out, const Polyline& piece) {
  for (const Vec2& p : piece) {
    if (out.empty() || (p - out.back()).norm() > 0.05) out.push_back(p);
  }
}

/// Points every `spacing` along `line` (and its last point).
Polyline resample(const Polyline& line, double spacing) {
  Polyline out{line.front()};
  double carry = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], b = line[i];
    const double l = (b - a).norm();
    double s = spacing - carry;
    while (s < l) {
      out.push_back(a + s / l * (b - a));
      s += spacing;
    }
    carry = l - (s - spacing);
  }
  if ((line.back() - out.back()).norm() > 0.25 * spacing) out.push_back(line.back());
  else out.back() = line.back();
  return out;
}

}  // namespace

Polyline route_centre_line(const Scenario& sc, const Route& route) {
  Polyline out;
  const CrLanelet& first = sc.lanelet(route.steps.front().change_from >= 0 ? route.steps.front().change_from
                                                                            : route.steps.front().lanelet);
  // The predecessor that continues most straight into the first lanelet.
  int before = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int p : first.predecessors) {
    const Polyline c = sc.lanelet(p).centre_line();
    const Polyline f = first.centre_line();
    const Vec2 a = c.back() - c[c.size() - 2], b = f[1] - f[0];
    const double turn = std::fabs(sim::wrap_angle(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x())));
    if (turn < best) best = turn, before = p;
  }
  if (before >= 0 && best < 0.5) append(out, sc.lanelet(before).centre_line());
  for (const RouteStep& step : route.steps) {
    const Polyline to = sc.lanelet(step.lanelet).centre_line();
    if (step.change_from < 0) {
      append(out, to);
      continue;
    }
    // Along the neighbour `from`, from its centre into ours: smoothstep in the arc-length fraction.
    const Polyline from = sc.lanelet(step.change_from).centre_line();
    const int n = std::max(8, static_cast<int>(polyline_length(from) / 1.0));
    Polyline blend;
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      const double w = u * u * (3.0 - 2.0 * u);
      blend.push_back((1.0 - w) * at_fraction(from, u) + w * at_fraction(to, u));
    }
    append(out, blend);
  }
  return out;
}

Polyline smooth(const Polyline& line, const ReferenceLineSettings& st) {
  Polyline p = resample(line, st.spacing);
  const int h = std::max(1, static_cast<int>(std::lround(st.half_window / st.spacing)));
  const int n = static_cast<int>(p.size());
  for (int pass = 0; pass < st.passes; ++pass) {
    Polyline q = p;
    for (int i = 1; i + 1 < n; ++i) {
      // A window that shrinks towards the ends, so the end points stay where they are.
      const int w = std::min({h, i, n - 1 - i});
      Vec2 sum = Vec2::Zero();
      for (int k = -w; k <= w; ++k) sum += p[static_cast<std::size_t>(i + k)];
      q[static_cast<std::size_t>(i)] = sum / (2 * w + 1);
    }
    p = std::move(q);
  }
  return resample(p, st.spacing);
}

sim::ReferencePath arc_spline(const Polyline& p, const ReferenceLineSettings& st) {
  const std::size_t n = p.size();
  if (n < 2) throw std::invalid_argument("a reference line needs at least 2 points");
  // Chord headings, unwrapped; tangent at each point = mean of the adjacent chords.
  std::vector<double> chord(n - 1), len(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 d = p[i + 1] - p[i];
    len[i] = d.norm();
    chord[i] = std::atan2(d.y(), d.x());
    if (i > 0) chord[i] = chord[i - 1] + sim::wrap_angle(chord[i] - chord[i - 1]);
  }
  std::vector<double> tangent(n);
  tangent[0] = chord[0];
  tangent[n - 1] = chord[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) tangent[i] = 0.5 * (chord[i - 1] + chord[i]);
  std::vector<sim::PathSegment> segments;
  Vec2 at = p[0];
  double yaw = tangent[0], s = 0.0;
  // The arc from (at, yaw) over points i … j (see the header), and whether every point in
  // between lies within `position_tolerance` of it (compared at equal arc length).
  auto arc = [&](std::size_t j, double length) {
    sim::PathSegment seg;
    seg.start = at;
    seg.yaw0 = yaw;
    seg.length = length;
    seg.kappa = (tangent[j] - yaw) / length;
    const Vec2 miss = p[j] - seg.point(length);
    const double lateral = miss.dot(Vec2(-std::sin(seg.yaw(length)), std::cos(seg.yaw(length))));
    seg.kappa += 0.5 * 2.0 * lateral / (length * length);
    if (std::fabs(seg.kappa) < 1e-12) seg.kappa = 0.0;
    return seg;
  };
  auto fits = [&](const sim::PathSegment& seg, std::size_t from, std::size_t j) {
    double u = 0.0;
    for (std::size_t k = from + 1; k <= j; ++k) {
      u += len[k - 1];
      if ((seg.point(u) - p[k]).norm() > st.position_tolerance) return false;
    }
    return true;
  };
  std::size_t i = 0;
  while (i + 1 < n) {
    std::size_t j = i + 1;
    double length = len[i];
    sim::PathSegment best = arc(j, length);
    while (j + 1 < n && length + len[j] <= st.max_segment) {
      const sim::PathSegment cand = arc(j + 1, length + len[j]);
      if (!fits(cand, i, j + 1)) break;
      best = cand;
      length += len[j];
      ++j;
    }
    best.s0 = s;
    segments.push_back(best);
    at = best.point(best.length);
    yaw = best.yaw(best.length);
    s += best.length;
    i = j;
  }
  return sim::ReferencePath(std::move(segments));
}

std::shared_ptr<sim::ScenarioRoad> make_ego_road(const Scenario& sc, const Route& route,
                                                 const ReferenceLineSettings& settings) {
  auto road = std::make_shared<sim::ScenarioRoad>();
  for (const CrLanelet& l : sc.lanelets) {
    sim::Lanelet s;
    s.id = l.id;
    s.left = l.left;
    s.right = l.right;
    s.successors = l.successors;
    s.left_neighbour = l.adjacent_left;
    s.right_neighbour = l.adjacent_right;
    road->map.add(std::move(s));
  }
  road->map.finalise();
  road->drivable = sim::DrivableArea(road->map);
  road->ego_path = std::make_shared<const sim::ReferencePath>(
      arc_spline(smooth(route_centre_line(sc, route), settings), settings));
  for (const RouteStep& step : route.steps) {
    const int from = step.change_from >= 0 ? step.change_from : step.lanelet;
    road->ego_chain.push_back(step.lanelet);
    road->ego_chain_s.push_back(road->ego_path->project(sc.lanelet(from).centre_line().front()).s);
  }
  // Monotone (a projection at a sharp turn can fall back a little).
  for (std::size_t i = 1; i < road->ego_chain_s.size(); ++i) {
    road->ego_chain_s[i] = std::max(road->ego_chain_s[i], road->ego_chain_s[i - 1]);
  }
  return road;
}

}  // namespace mpcb::commonroad

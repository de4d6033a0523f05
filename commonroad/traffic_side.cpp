#include "commonroad/traffic_side.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace mpcb::commonroad {

const char* to_string(TrafficSide side) { return side == TrafficSide::kRight ? "right" : "left"; }

TrafficSide traffic_side(const Scenario& sc) {
  int left = 0, right = 0;
  for (const CrLanelet& l : sc.lanelets) {
    if (l.adjacent_left && !l.adjacent_left->same_direction) ++left;
    if (l.adjacent_right && !l.adjacent_right->same_direction) ++right;
  }
  if (left > right) return TrafficSide::kRight;
  if (right > left) return TrafficSide::kLeft;
  static const std::array<const char*, 21> kLeftHand{"AUS", "JPN", "HKG", "IND", "JEY", "IMN", "IRL", "JAM", "KEN", "MLT", "MYS",
                                                     "NPL", "NZL", "ZAF", "SGP", "THA", "GBR", "IDN", "MAC", "PAK", "CYP"};
  return std::find(kLeftHand.begin(), kLeftHand.end(), sc.country) != kLeftHand.end() ? TrafficSide::kLeft : TrafficSide::kRight;
}

namespace {
Vec2 flip(const Vec2& p) { return {p.x(), -p.y()}; }
void flip(Polyline& line) {
  for (Vec2& p : line) p = flip(p);
}
void flip(Shape& shape) {
  for (ShapeElement& e : shape) {
    e.center = flip(e.center);
    e.orientation = -e.orientation;
    flip(e.vertices);
  }
}
void flip(CrState& s) {
  s.position = flip(s.position);
  s.orientation = -s.orientation;
  s.yaw_rate = -s.yaw_rate;
  s.slip_angle = -s.slip_angle;
}
}  // namespace

Scenario mirrored(const Scenario& in) {
  Scenario sc = in;
  for (CrLanelet& l : sc.lanelets) {
    flip(l.left);
    flip(l.right);
    std::swap(l.left, l.right);
    std::swap(l.left_marking, l.right_marking);
    std::swap(l.adjacent_left, l.adjacent_right);
    if (l.stop_line && l.stop_line->points) {
      auto& [a, b] = *l.stop_line->points;
      a = flip(a);
      b = flip(b);
      std::swap(a, b);
    }
  }
  for (TrafficSign& s : sc.signs) {
    if (s.position) s.position = flip(*s.position);
  }
  for (Obstacle& o : sc.obstacles) {
    flip(o.shape);
    for (CrState& s : o.states) flip(s);
  }
  for (PlanningProblem& p : sc.problems) {
    flip(p.initial);
    for (GoalState& g : p.goals) {
      flip(g.position_shapes);
      if (g.orientation) g.orientation = Interval{-g.orientation->hi, -g.orientation->lo};
    }
  }
  return sc;
}

}  // namespace mpcb::commonroad

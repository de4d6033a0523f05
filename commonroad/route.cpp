#include "commonroad/route.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>

namespace mpcb::commonroad {

double polyline_length(const Polyline& line) {
  double s = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) s += (line[i] - line[i - 1]).norm();
  return s;
}

double lanelet_heading_at(const CrLanelet& l, const Vec2& p) {
  const Polyline c = l.centre_line();
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const double d = sim::distance_to_segment(p, c[i], c[i + 1]);
    if (d < best_d) best_d = d, best = i;
  }
  const Vec2 t = c[best + 1] - c[best];
  return std::atan2(t.y(), t.x());
}

std::string Route::describe() const {
  std::string out;
  for (const RouteStep& s : steps) {
    if (!out.empty()) out += " → ";
    if (s.change_from >= 0) out += std::to_string(s.change_from) + " ⇒ ";
    out += std::to_string(s.lanelet);
  }
  return out;
}

namespace {

bool forbidden(const CrLanelet& l) {
  return l.has_type("sidewalk") || l.has_type("crosswalk") || l.has_type("bicycleLane") || l.has_type("busLane");
}

double end_heading(const CrLanelet& l) {
  const Polyline c = l.centre_line();
  const Vec2 t = c.back() - c[c.size() - 2];
  return std::atan2(t.y(), t.x());
}
/// The successor of `l` that turns least (not forbidden), or -1.
int straightest_successor(const Scenario& sc, const CrLanelet& l) {
  int best = -1;
  double best_turn = std::numeric_limits<double>::infinity();
  for (int s : l.successors) {
    const CrLanelet& n = sc.lanelet(s);
    if (forbidden(n)) continue;
    const double turn = std::fabs(sim::wrap_angle(end_heading(n) - end_heading(l)));
    if (turn < best_turn) best_turn = turn, best = s;
  }
  return best;
}

/// Appends lanelets straight on until the route is `length` long past `from`.
void extend_straight(const Scenario& sc, Route& route, double length) {
  double added = 0.0;
  std::set<int> seen;
  for (const RouteStep& s : route.steps) seen.insert(s.lanelet);
  while (added < length) {
    const int next = straightest_successor(sc, sc.lanelet(route.steps.back().lanelet));
    if (next < 0 || seen.count(next)) break;
    seen.insert(next);
    route.steps.push_back({next, -1});
    added += polyline_length(sc.lanelet(next).centre_line());
  }
}

}  // namespace

bool lanelet_in_goal(const Scenario& sc, const RoadArea& road, const GoalState& goal, int id, bool touching) {
  for (int g : goal.position_lanelets) {
    if (g == id) return true;
  }
  (void)sc;
  if (touching) return !goal.position_shapes.empty() && bg::intersects(place_shape(goal.position_shapes, Vec2::Zero(), 0.0), road.polygon(id));
  // A shape's lanelets: those holding its centre (a lanelet that only touches the shape's edge
  // would send the route past it).
  for (const ShapeElement& e : goal.position_shapes) {
    BPoint centre(e.center.x(), e.center.y());
    if (e.kind == ShapeElement::Kind::kPolygon) bg::centroid(make_polygon(e.vertices), centre);
    if (bg::covered_by(centre, road.polygon(id))) return true;
  }
  return false;
}

Route plan_route(const Scenario& sc, const RoadArea& road, const PlanningProblem& pp, const RouteSettings& settings) {
  const Vec2 p0 = pp.initial.position;
  const double yaw0 = pp.initial.orientation;
  // Start lanelets: those holding the start point and running the ego's way, best aligned first.
  std::vector<std::pair<double, int>> starts;
  for (int id : road.lanelets_at(p0)) {
    const double err = std::fabs(sim::wrap_angle(lanelet_heading_at(sc.lanelet(id), p0) - yaw0));
    if (err <= settings.max_heading_error) starts.emplace_back(err, id);
  }
  if (starts.empty()) {
    // Not inside any lanelet (a start on the very edge): the nearest aligned centre line.
    double best = 5.0;
    for (const CrLanelet& l : sc.lanelets) {
      const Polyline c = l.centre_line();
      for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        const double d = sim::distance_to_segment(p0, c[i], c[i + 1]);
        const double err = std::fabs(sim::wrap_angle(lanelet_heading_at(l, p0) - yaw0));
        if (d < best && err <= settings.max_heading_error) best = d, starts = {{err, l.id}};
      }
    }
  }
  if (starts.empty()) {
    throw std::runtime_error(sc.file + ": planning problem " + std::to_string(pp.id) +
                             ": the initial position lies in no lanelet running in the initial orientation");
  }
  std::sort(starts.begin(), starts.end());

  const GoalState* goal = nullptr;
  for (const GoalState& g : pp.goals) {
    if (g.has_position()) {
      goal = &g;
      break;
    }
  }
  Route route;
  if (!goal) {
    route.steps.push_back({starts.front().second, -1});
    extend_straight(sc, route, settings.min_length);
    return route;
  }

  using Node = std::pair<int, int>;
  const Node none{-1, -1};
  Node found = none;
  std::map<Node, Node> parent;
  // Lanelets holding a goal shape's centre first; those that only touch it if none is reachable.
  for (const bool touching : {false, true}) {
    if (found != none) break;
    parent.clear();
    // Dijkstra over (lanelet, lanelet it is entered from by a lane change or -1); the cost of a
    // node is the length driven to its end.
    std::map<Node, double> cost;
    using Entry = std::pair<double, Node>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    auto length = [&](int id) { return polyline_length(sc.lanelet(id).centre_line()); };
    auto push = [&](const Node& n, double c, const Node& from) {
      const auto it = cost.find(n);
      if (it != cost.end() && it->second <= c) return;
      cost[n] = c;
      parent[n] = from;
      open.push({c, n});
    };
    for (const auto& [err, id] : starts) {
      // A start lanelet other than the best aligned one costs a little more (ties to the aligned).
      const double bias = 5.0 * err;
      push({id, -1}, length(id) + bias, none);
      const CrLanelet& l = sc.lanelet(id);
      for (const auto& nb : {l.adjacent_left, l.adjacent_right}) {
        if (nb && nb->same_direction && !forbidden(sc.lanelet(nb->id))) {
          push({nb->id, id}, length(id) + settings.lane_change_cost + bias, none);
        }
      }
    }
    while (!open.empty()) {
      const auto [c, n] = open.top();
      open.pop();
      if (c > cost[n]) continue;
      if (lanelet_in_goal(sc, road, *goal, n.first, touching)) {
        found = n;
        break;
      }
      for (int s : sc.lanelet(n.first).successors) {
        const CrLanelet& next = sc.lanelet(s);
        if (forbidden(next)) continue;
        push({s, -1}, c + length(s), n);
        for (const auto& nb : {next.adjacent_left, next.adjacent_right}) {
          if (nb && nb->same_direction && !forbidden(sc.lanelet(nb->id))) {
            push({nb->id, s}, c + length(s) + settings.lane_change_cost, n);
          }
        }
      }
    }
  }
  if (found == none) {
    throw std::runtime_error(sc.file + ": planning problem " + std::to_string(pp.id) +
                             ": no route from lanelet " + std::to_string(starts.front().second) +
                             " to the goal region along successors and same-direction neighbours");
  }
  std::vector<RouteStep> reversed;
  for (Node n = found; n != none; n = parent[n]) reversed.push_back({n.first, n.second});
  route.steps.assign(reversed.rbegin(), reversed.rend());
  route.reaches_goal_at = static_cast<int>(route.steps.size()) - 1;
  extend_straight(sc, route, settings.min_length);
  return route;
}

}  // namespace mpcb::commonroad

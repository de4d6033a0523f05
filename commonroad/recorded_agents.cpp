#include "commonroad/recorded_agents.hpp"

#include <algorithm>
#include <cmath>

namespace mpcb::commonroad {

std::pair<double, double> shape_extent(const Shape& shape) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto add = [&](const Vec2& p) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  };
  for (const ShapeElement& e : shape) {
    switch (e.kind) {
      case ShapeElement::Kind::kRectangle:
        for (const Vec2& c : sim::OrientedBox{e.center, e.orientation, e.length, e.width}.corners()) add(c);
        break;
      case ShapeElement::Kind::kCircle:
        add(e.center - Vec2(e.radius, e.radius));
        add(e.center + Vec2(e.radius, e.radius));
        break;
      case ShapeElement::Kind::kPolygon:
        for (const Vec2& p : e.vertices) add(p);
        break;
    }
  }
  // Centred on the state position: the extent reaches the farther side both ways.
  return {2.0 * std::max(std::fabs(x0), std::fabs(x1)), 2.0 * std::max(std::fabs(y0), std::fabs(y1))};
}

std::vector<sim::Agent> make_agents(const Scenario& sc, const std::set<int>& excluded) {
  std::vector<sim::Agent> agents;
  for (const Obstacle& o : sc.obstacles) {
    if (excluded.count(o.id)) continue;
    sim::Agent a;
    a.id = o.id;
    const auto [length, width] = shape_extent(o.shape);
    a.length = length;
    a.width = width;
    if (o.is_static) {
      a.kind = sim::AgentKind::kObstacle;
      a.motion = sim::StaticPose{o.states[0].position, o.states[0].orientation};
    } else {
      a.kind = o.type == "pedestrian" ? sim::AgentKind::kPedestrian : sim::AgentKind::kVehicle;
      if (a.kind == sim::AgentKind::kPedestrian) a.length = a.width = std::max(length, width);
      sim::RecordedMotion m;
      m.t0 = o.first_step() * sc.dt;
      m.dt = sc.dt;
      for (std::size_t k = 0; k < o.states.size(); ++k) {
        const CrState& s = o.states[k];
        m.positions.push_back(s.position);
        m.yaws.push_back(s.orientation);
        double v = s.velocity;
        if (!s.has_velocity) {
          // No recorded speed: the distance to the neighbouring state over the step.
          const std::size_t j = k + 1 < o.states.size() ? k + 1 : k - 1;
          v = (o.states[j].position - s.position).norm() / sc.dt;
        }
        m.speeds.push_back(v);
      }
      a.motion = std::move(m);
    }
    agents.push_back(std::move(a));
  }
  return agents;
}

}  // namespace mpcb::commonroad

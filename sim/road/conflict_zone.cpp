#include "sim/road/conflict_zone.hpp"

#include <cmath>

#include "sim/agents/agents.hpp"
#include "sim/agents/collision.hpp"
#include "sim/drive/world.hpp"

namespace mpcb::sim {

namespace {

OrientedBox pose_on(const ReferencePath& path, double s, double length, double width) {
  return {path.point(s), path.yaw(s), length, width};
}

Footprint grown(const Footprint& f, double margin) {
  if (const auto* c = std::get_if<Circle>(&f)) return Circle{c->centre, c->radius + margin};
  OrientedBox b = std::get<OrientedBox>(f);
  b.length += 2.0 * margin;
  b.width += 2.0 * margin;
  return b;
}

}  // namespace

ConflictArea make_conflict_area(std::string name, const OrientedBox& area, const ReferencePath& path,
                                double ego_length, double ego_width) {
  ConflictArea c;
  c.name = std::move(name);
  c.area = area;
  const double ds = 0.05;
  bool inside = false;
  for (double s = 0.0; s <= path.length(); s += ds) {
    if (!overlaps(pose_on(path, s, ego_length, ego_width), area)) {
      if (inside) break;  // one span: the path crosses an area once
      continue;
    }
    if (!inside) c.s_enter = s;
    inside = true;
    c.s_exit = s;
  }
  if (!inside) return c;
  const int n = static_cast<int>(std::ceil((c.s_exit - c.s_enter) / 0.5));
  for (int k = 0; k <= n; ++k) {
    const double s = n == 0 ? c.s_enter : c.s_enter + (c.s_exit - c.s_enter) * k / n;
    c.swept.push_back(pose_on(path, s, ego_length, ego_width));
  }
  return c;
}

std::vector<builder::ConflictZone> predict_conflict_zones(const std::vector<ConflictArea>& areas,
                                                          const World& w,
                                                          const OccupancyPrediction& pr) {
  std::vector<builder::ConflictZone> zones;
  const Vec2 ego(w.ego.x, w.ego.y);
  const double ego_s = w.ego_s();
  const int steps = static_cast<int>(std::floor(pr.horizon / pr.step + 1e-9));
  for (const ConflictArea& a : areas) {
    if (a.swept.empty() || a.s_exit < ego_s) continue;
    builder::ConflictZone z;
    z.s_enter = a.s_enter;
    z.s_exit = a.s_exit;
    // A circle around what the ego sweeps, for a cheap first test.
    Vec2 centre = Vec2::Zero();
    for (const OrientedBox& b : a.swept) centre += b.centre;
    centre /= static_cast<double>(a.swept.size());
    double reach = 0.0;
    for (const OrientedBox& b : a.swept) {
      reach = std::max(reach, (b.centre - centre).norm() + 0.5 * std::hypot(b.length, b.width));
    }
    for (const Agent& agent : w.agents) {
      const AgentState now = agent.state_at(w.time);
      if ((now.position - ego).norm() > pr.radius) continue;
      const double agent_reach = 0.5 * std::hypot(agent.length, agent.width) + pr.margin;
      double t_from = -1.0, t_to = -1.0;
      for (int k = 0; k <= steps; ++k) {
        const double t = k * pr.step;
        AgentState st = now;
        st.position += t * now.velocity;
        if ((st.position - centre).norm() > reach + agent_reach) continue;
        const Footprint f = grown(footprint_of(agent, st), pr.margin);
        bool hit = false;
        for (const OrientedBox& b : a.swept) {
          if (overlaps(b, f)) {
            hit = true;
            break;
          }
        }
        if (!hit) continue;
        if (t_from < 0.0) t_from = t;
        t_to = t;
      }
      if (t_from >= 0.0) z.occupancy.push_back({agent.id, t_from, t_to});
    }
    zones.push_back(std::move(z));
  }
  return zones;
}

}  // namespace mpcb::sim

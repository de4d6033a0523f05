#include "sim/drive/observation_builder.hpp"

#include <algorithm>

#include "sim/road/frenet.hpp"

namespace mpcb::sim {

builder::Observation observe(const Scenario& sc, const World& w) {
  const ReferencePath& path = *w.road->ego_path;
  builder::Observation obs;
  obs.time = w.time;
  const Vec2 ego_p(w.ego.x, w.ego.y);
  const PathProjection pr = path.project(ego_p);
  obs.ego.s = pr.s;
  obs.ego.d = pr.d;
  obs.ego.heading = wrap_angle(w.ego.yaw - path.yaw(pr.s));
  obs.ego.v = w.ego.v;
  obs.ego.a = w.ego.a;
  obs.ego.delta = w.ego.delta;
  obs.ego.vy = w.ego.vy;
  obs.ego.yaw_rate = w.ego.yaw_rate;
  // Observed perfectly, as the agents' states are (or not at all: 0).
  obs.road_friction = sc.simulation.observe_friction ? sc.ego_vehicle.mu : 0.0;

  std::vector<std::pair<double, builder::AgentObservation>> seen;
  for (const Agent& a : w.agents) {
    if (!a.present_at(w.time)) continue;
    const AgentState st = a.state_at(w.time);
    const double dist = (st.position - ego_p).norm();
    if (dist > sc.simulation.observation_radius) continue;
    const FrenetState f = to_frenet(path, WorldState2{st.position, st.yaw, st.velocity});
    builder::AgentObservation o;
    o.id = a.id;
    o.kind = a.kind;
    o.s = f.s;
    o.d = f.d;
    o.vs = f.vs;
    o.vd = f.vd;
    // The rate of change of its speed over the last control period, differenced from its true
    // states as a tracker would (0 where it has only just appeared).
    constexpr double kDifference = 0.01;
    if (w.time >= kDifference && a.present_at(w.time - kDifference)) {
      o.acceleration = (st.speed() - a.state_at(w.time - kDifference).speed()) / kDifference;
    }
    o.heading = f.heading;
    o.length = a.length;
    o.width = a.width;
    seen.emplace_back(dist, o);
  }
  std::sort(seen.begin(), seen.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second.id < y.second.id;
  });
  for (auto& [dist, o] : seen) obs.agents.push_back(o);

  obs.curvature = path.curvature_profile();
  const auto [d_min, d_max] = w.road->lateral_bounds(pr.s);
  obs.d_min = d_min;
  obs.d_max = d_max;
  const SimulationSettings& sim = sc.simulation;
  obs.conflict_zones = predict_conflict_zones(
      w.road->conflict_areas, w,
      {sim.observation_radius, sim.occupancy_horizon, sim.occupancy_step, sim.occupancy_margin});
  const double radius = sc.simulation.observation_radius;
  for (const builder::RoadZone& z : sc.zones) {
    if (z.s_end >= pr.s - radius && z.s_begin <= pr.s + radius) obs.zones.push_back(z);
  }
  return obs;
}

}  // namespace mpcb::sim

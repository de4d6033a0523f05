#include "sim/agents/agents.hpp"

#include <algorithm>
#include <cmath>

namespace mpcb::sim {

namespace {
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;
}  // namespace

const char* to_string(AgentKind kind) {
  switch (kind) {
    case AgentKind::kVehicle: return "vehicle";
    case AgentKind::kPedestrian: return "pedestrian";
    case AgentKind::kObstacle: return "obstacle";
  }
  return "?";
}

std::pair<double, double> PathMotion::travelled(double t) const {
  double time = 0.0, v = speed, distance = 0.0;
  // Constant speed up to each change's start, then its acceleration until the target or the next
  // change's start, whichever comes first.
  for (std::size_t k = 0; k < speed_changes.size() && speed_changes[k].start < t; ++k) {
    const SpeedChange& c = speed_changes[k];
    const double from = std::max(c.start, time);
    distance += v * (from - time);
    const double until = std::min(t, k + 1 < speed_changes.size() ? speed_changes[k + 1].start : t);
    const double a = (c.target >= v ? 1.0 : -1.0) * std::abs(c.acceleration);
    const double reach = a != 0.0 ? (c.target - v) / a : 0.0;  // time to reach the target, ≥ 0
    const double dt = std::clamp(until - from, 0.0, reach);
    distance += v * dt + 0.5 * a * dt * dt;
    v = dt == reach ? c.target : v + a * dt;
    time = from + dt;
  }
  distance += v * std::max(0.0, t - time);
  return {distance, v};
}

std::string Agent::name() const { return std::string(to_string(kind)) + "/" + std::to_string(id); }

AgentState Agent::state_at(double t) const {
  return std::visit(
      Overloaded{
          [&](const PathMotion& m) {
            const auto [travelled, speed] = m.travelled(t);
            const double s = m.s0 + travelled;
            AgentState st;
            st.yaw = m.path->yaw(s);
            st.position = m.path->point(s) + m.d * m.path->normal(s);
            st.velocity = (1.0 - m.path->curvature(s) * m.d) * speed * heading_vector(st.yaw);
            return st;
          },
          [&](const WalkMotion& m) {
            AgentState st;
            st.yaw = std::atan2(m.direction.y(), m.direction.x());
            const double tw = std::max(0.0, t - m.start_time);
            double walked = m.speed * tw;
            bool moving = t > m.start_time;
            if (m.stop_after >= 0.0 && m.speed > 0.0) {
              const double t_stop = m.stop_after / m.speed;
              if (tw >= t_stop && tw < t_stop + m.stop_duration) {
                walked = m.stop_after;
                moving = false;
              } else if (tw >= t_stop + m.stop_duration) {
                walked = m.speed * (tw - m.stop_duration);
                if (m.turn_back) {
                  walked = 2.0 * m.stop_after - walked;  // back past the start and on
                  st.yaw = std::atan2(-m.direction.y(), -m.direction.x());
                  st.position = m.start + walked * m.direction;
                  st.velocity = -m.speed * m.direction;
                  return st;
                }
              }
            }
            st.position = m.start + walked * m.direction;
            st.velocity = moving ? Vec2(m.speed * m.direction) : Vec2::Zero();
            return st;
          },
          [&](const StaticPose& p) {
            AgentState st;
            st.position = p.position;
            st.yaw = p.yaw;
            return st;
          },
          [&](const RecordedMotion& m) {
            const std::size_t n = m.positions.size();
            const double u = std::clamp((t - m.t0) / m.dt, 0.0, static_cast<double>(n - 1));
            const std::size_t k = std::min(static_cast<std::size_t>(u), n > 1 ? n - 2 : 0);
            const std::size_t k1 = std::min(k + 1, n - 1);
            const double f = u - static_cast<double>(k);
            AgentState st;
            st.position = (1.0 - f) * m.positions[k] + f * m.positions[k1];
            st.yaw = m.yaws[k] + f * wrap_angle(m.yaws[k1] - m.yaws[k]);
            const double speed = (1.0 - f) * m.speeds[k] + f * m.speeds[k1];
            st.velocity = speed * heading_vector(st.yaw);
            return st;
          }},
      motion);
}

bool Agent::present_at(double t) const {
  if (const auto* m = std::get_if<RecordedMotion>(&motion)) {
    constexpr double kEps = 1e-9;
    return t >= m->t0 - kEps && t <= m->t_last() + kEps;
  }
  return true;
}

Footprint footprint_of(const Agent& agent, const AgentState& st) {
  if (agent.kind == AgentKind::kPedestrian) return Circle{st.position, 0.5 * agent.length};
  return OrientedBox{st.position, st.yaw, agent.length, agent.width};
}

Footprint Agent::footprint_at(double t) const { return footprint_of(*this, state_at(t)); }

bool overlaps(const OrientedBox& box, const Footprint& f) {
  return std::visit([&](const auto& shape) { return sim::overlaps(box, shape); }, f);
}

bool overlaps(const Footprint& a, const Footprint& b) {
  return std::visit([](const auto& x, const auto& y) { return sim::overlaps(x, y); }, a, b);
}

Agent make_vehicle(int id, std::shared_ptr<const ReferencePath> path, double s0, double speed,
                   double d, double length, double width) {
  Agent a;
  a.id = id;
  a.kind = AgentKind::kVehicle;
  a.length = length;
  a.width = width;
  a.motion = PathMotion{std::move(path), s0, d, speed, {}};
  return a;
}

Agent make_pedestrian(int id, const WalkMotion& walk, double radius) {
  Agent a;
  a.id = id;
  a.kind = AgentKind::kPedestrian;
  a.length = a.width = 2.0 * radius;
  a.motion = walk;
  return a;
}

Agent make_obstacle(int id, const Vec2& position, double yaw, double size) {
  Agent a;
  a.id = id;
  a.kind = AgentKind::kObstacle;
  a.length = a.width = size;
  a.motion = StaticPose{position, yaw};
  return a;
}

}  // namespace mpcb::sim

#include "sim/road/frenet.hpp"

namespace mpcb::sim {

FrenetState to_frenet(const ReferencePath& path, const WorldState2& w) {
  const PathProjection pr = path.project(w.position);
  FrenetState f;
  f.s = pr.s;
  f.d = pr.d;
  f.heading = wrap_angle(w.yaw - path.yaw(pr.s));
  const double scale = 1.0 - path.curvature(pr.s) * pr.d;
  f.vs = w.velocity.dot(path.tangent(pr.s)) / scale;
  f.vd = w.velocity.dot(path.normal(pr.s));
  return f;
}

WorldState2 to_world(const ReferencePath& path, const FrenetState& f) {
  WorldState2 w;
  const Vec2 t = path.tangent(f.s), n = path.normal(f.s);
  w.position = path.point(f.s) + f.d * n;
  w.yaw = wrap_angle(f.heading + path.yaw(f.s));
  w.velocity = (1.0 - path.curvature(f.s) * f.d) * f.vs * t + f.vd * n;
  return w;
}

}  // namespace mpcb::sim

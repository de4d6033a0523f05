#pragma once
/// World ↔ Frenet transforms of poses and velocities relative to a ReferencePath.
///
/// A world point p has Frenet coordinates (s, d) with p = c(s) + d·n(s), c the path, n its left
/// normal. Differentiating, with t the tangent, θ_p the path heading and κ its curvature:
///   ṗ = (1 − κ d) ṡ t + ḋ n,   so   ṡ = (ṗ·t)/(1 − κ d),   ḋ = ṗ·n.
/// Headings are relative to the path: θ = ψ − θ_p(s), wrapped to (−π, π].
/// The transforms are exact inverses wherever 1 − κ d > 0 (not beyond a turn's centre).

#include "sim/road/reference_path.hpp"

namespace mpcb::sim {

struct WorldState2 {
  Vec2 position = Vec2::Zero();
  double yaw = 0.0;
  Vec2 velocity = Vec2::Zero();  ///< world-frame velocity of the point
};

struct FrenetState {
  double s = 0.0, d = 0.0;
  double heading = 0.0;     ///< ψ − θ_path(s)
  double vs = 0.0;          ///< ṡ, rate of arc length [m/s]
  double vd = 0.0;          ///< ḋ [m/s]
};

FrenetState to_frenet(const ReferencePath& path, const WorldState2& w);
WorldState2 to_world(const ReferencePath& path, const FrenetState& f);

}  // namespace mpcb::sim

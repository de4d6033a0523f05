#pragma once
/// The ego block "ego" and the input space U, shared by every primitive of the library.
///
/// Layout (Frenet frame of the reference line, SI units):
///
///   index  name    meaning
///   0      x       arc length s of the ego reference point (the centre of gravity) [m]
///   1      y       lateral offset d of that point, positive to the left [m]
///   2      theta   heading relative to the tangent of the reference line [rad]
///   3      v       longitudinal speed in the body frame, v_x [m/s]
///   4      a       longitudinal acceleration, v̇ = a [m/s²]
///   5      delta   front steering angle δ [rad]
///   6      vy      lateral velocity of the centre of gravity in the body frame [m/s]
///   7      r       yaw rate ψ̇ [rad/s]
///
///   inputs U = {ddelta, da} = {δ̇, ȧ}  (paper: U is common to every problem)
///
/// Why this layout and not Table I's [x, y, θ, θ̇, v, a, δ, δ̇]:
/// - KBM and DBM bring the *same* block, so switching between them (KBM at low speed, DBM above)
///   keeps the state dimension and the warm start. The dynamic bicycle needs vy and r as states;
///   the kinematic one carries them too and lets them follow their kinematic values through a fast
///   first-order lag, so at the moment of a switch they hold consistent values.
/// - δ̇ and ȧ are the inputs, not states: the paper's U = {δ̇, ȧ}, and Table I's costs read them as
///   "u.ddelta" and "u.da".
/// - θ̇ of Table I's costs is the time derivative of the state θ, the heading rate *relative to the
///   path*: θ̇ = r − κ(s)·ṡ (see frenet_rates below). It is derived, not stored. On a curved
///   reference (the right turn of TI) penalising r itself would fight the turn; penalising the
///   relative rate does not.
///
/// Frenet kinematics (both models), with κ(s) the curvature of the reference line:
///   ṡ = (v cosθ − vy sinθ) / (1 − κ y),   ẏ = v sinθ + vy cosθ,   θ̇ = r − κ ṡ.

#include <array>
#include <string>

#include "ocp/problem.hpp"

namespace mpcb::primitives {

inline constexpr const char* kEgoBlock = "ego";

namespace ego {
inline constexpr int kX = 0, kY = 1, kTheta = 2, kV = 3, kA = 4, kDelta = 5, kVy = 6, kR = 7;
inline constexpr int kSize = 8;
inline constexpr std::array<const char*, kSize> kNames = {"x", "y", "theta", "v",
                                                          "a", "delta", "vy", "r"};
/// "ego.<name>" for term arguments.
inline std::string var(int i) { return std::string(kEgoBlock) + "." + kNames[static_cast<std::size_t>(i)]; }
}  // namespace ego

/// Inputs, in this order.
namespace input {
inline constexpr int kDdelta = 0, kDa = 1;
inline constexpr int kSize = 2;
inline constexpr std::array<const char*, kSize> kNames = {"ddelta", "da"};
inline std::string var(int i) { return std::string(ocp::kInputBlock) + "." + kNames[static_cast<std::size_t>(i)]; }
}  // namespace input

/// U = {ddelta, da}.
inline ocp::InputSpace input_space() { return ocp::InputSpace{{"ddelta", "da"}}; }

/// Agent blocks "pv/<id>" and "ped/<id>": [x, y, vx, vy] in the Frenet frame, constant velocity.
/// (agent::block also names the "cv/<id>" blocks, whose layout is that of namespace crossing.)
namespace agent {
inline constexpr int kX = 0, kY = 1, kVx = 2, kVy = 3;
inline constexpr int kSize = 4;
inline constexpr std::array<const char*, kSize> kNames = {"x", "y", "vx", "vy"};
inline std::string block(const char* kind, int id) { return std::string(kind) + "/" + std::to_string(id); }
}  // namespace agent

/// Crossing-vehicle blocks "cv/<id>": [x, y, heading, speed], a vehicle going straight at constant
/// speed in the *world*, in the Frenet frame of a curved reference: ẋ = v cosφ / (1 − κ y),
/// ẏ = v sinφ, φ̇ = −κ ẋ (the path turns under it), v̇ = 0. At the intersection the reference
/// bends through the junction while the crossing traffic does not, and a constant Frenet velocity
/// would predict it on a curve.
namespace crossing {
inline constexpr int kX = 0, kY = 1, kHeading = 2, kSpeed = 3;
inline constexpr int kSize = 4;
inline constexpr std::array<const char*, kSize> kNames = {"x", "y", "heading", "speed"};
}  // namespace crossing

}  // namespace mpcb::primitives

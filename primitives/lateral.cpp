// Lateral task primitives: LK, Avoid, LC (Table I, "Lateral Task").
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "primitives/detail/ego_circles.hpp"
#include "primitives/detail/math.hpp"
#include "primitives/detail/straight_road_terms.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

namespace {

using namespace detail;  // NOLINT: the smooth math of the terms

struct LateralWeights {
  double q_y, q_y_dot, q_theta, q_theta_dot, q_delta, q_delta_dot;
};

/// Table I's part shared by LK, Avoid and LC:
///   J = {‖y − y_ref‖² + ‖ẏ‖² + ‖θ − θ_κ‖² + ‖θ̇‖² + ‖δ − δ_κ‖² + ‖δ̇‖²}_Q   (y only with a reference)
/// Additions to Table I (docs/primitives.md): ẏ = v sinθ + vy cosθ, the lateral speed, so that
/// the lateral response keeps its time constant sqrt(q_y_dot / q_y) at every speed (a weight on θ
/// alone makes a lane change at 20 m/s (20²/q_theta)× faster than at 1 m/s); and θ, δ measured
/// from their values on a steady turn along the reference, δ_κ = atan(L κ(s)) and
/// θ_κ = −atan(l_r κ(s)) (the CG's slip: its velocity, not its yaw, follows the path), so that
/// neither term pulls the ego off a curved reference (TI's turn: δ_κ ≈ 0.48, θ_κ ≈ 0.28 rad).
///   g = [y_min − y_low(front), y_min − y_low(rear), y_high(front) − y_max, y_high(rear) − y_max,
///        δ_min − δ, δ − δ_max]
/// y_low / y_high: the lateral offsets of the ego footprint's outer corners (below), y_min / y_max
/// the road edges.
/// θ̇ = r − κ(s) ṡ, the rate of the relative heading (ego_state.hpp). Terminal cost: the state
/// part of J at x_N times terminal_weight = terminal_scale · Δτ.
/// Returns the index of y_ref (−1 without a reference).
int add_lateral_common(ocp::Primitive& p, const Config& c, const LateralWeights& w,
                       std::optional<double> y_ref) {
  const int iyref = y_ref ? p.add_parameter("y_ref", *y_ref) : -1;
  const int iymin = p.add_parameter("y_min", c.limits.y_min);
  const int iymax = p.add_parameter("y_max", c.limits.y_max);
  const int idmin = p.add_parameter("delta_min", c.limits.delta_min);
  const int idmax = p.add_parameter("delta_max", c.limits.delta_max);
  const int iqy = y_ref ? p.add_parameter("q_y", w.q_y) : -1;
  const int iqyd = p.add_parameter("q_y_dot", w.q_y_dot);
  const int iqth = p.add_parameter("q_theta", w.q_theta);
  const int iqthd = p.add_parameter("q_theta_dot", w.q_theta_dot);
  const int iqd = p.add_parameter("q_delta", w.q_delta);
  const int iqdd = p.add_parameter("q_delta_dot", w.q_delta_dot);
  const int iterm = p.add_parameter("terminal_weight", c.cost.terminal_scale * c.horizon.dt);
  const int curv = add_curvature_parameters(p, c);
  const double wheelbase = c.vehicle.wheelbase;
  const double cg_to_rear_axle = c.vehicle.l_r;

  // The cost's rates and its pose part read different arguments, and forward second-order AD
  // costs the square of the arguments a term declares: so the stage cost is three terms (the
  // rates over x, y, θ, v, vy, r; the pose over x, y, θ, δ; δ̇ alone), and their sum the
  // terminal cost. x only brings κ(s).
  // a = x, y, theta, v, vy, r
  const auto rate_part = [=](const auto* a, const double* q) {
    return with_curvature(a[0], q + curv, [&](const auto& kappa) {
      const auto c = cos(a[2]);
      const auto sn = sin(a[2]);
      const auto y_dot = a[3] * sn + a[4] * c;
      const auto theta_dot = heading_rate(kappa, a[1], c, sn, a[3], a[4], a[5]);
      return q[iqyd] * square(y_dot) + q[iqthd] * square(theta_dot);
    });
  };
  // a = x, y, theta, delta
  const auto pose_part = [=](const auto* a, const double* q) {
    return with_curvature(a[0], q + curv, [&](const auto& kappa) {
      const auto delta_kappa = atan(wheelbase * kappa);
      const auto theta_kappa = -atan(cg_to_rear_axle * kappa);
      auto j = q[iqth] * square(a[2] - theta_kappa) + q[iqd] * square(a[3] - delta_kappa);
      if (iyref >= 0) j = j + q[iqy] * square(a[1] - q[iyref]);
      return j;
    });
  };
  const std::vector<std::string> rate_args = {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta),
                                              ego::var(ego::kV),  ego::var(ego::kVy), ego::var(ego::kR)};
  const std::string delta = ego::var(ego::kDelta);
  std::vector<std::string> terminal_args = rate_args;  // a = x, y, theta, v, vy, r, delta
  terminal_args.push_back(delta);
  p.add_terminal_cost("J_N", ocp::make_function<7, 1>([=](const auto* a, const double* q, auto* out) {
                        using T = std::decay_t<decltype(a[0])>;
                        const std::array<T, 4> pose = {a[0], a[1], a[2], a[6]};
                        out[0] = q[iterm] * (rate_part(a, q) + pose_part(pose.data(), q));
                      }),
                      terminal_args);
  p.add_stage_cost("J_rate",
                   std::make_shared<StraightRateCost>(
                       ocp::make_function<6, 1>([=](const auto* a, const double* q, auto* out) {
                         out[0] = rate_part(a, q);
                       }),
                       StraightRateCost::Parameters{curv, iqyd, iqthd}),
                   rate_args);
  p.add_stage_cost("J_pose", ocp::make_function<4, 1>([=](const auto* a, const double* q, auto* out) {
                     out[0] = pose_part(a, q);
                   }),
                   {rate_args[0], rate_args[1], rate_args[2], delta});
  p.add_stage_cost("J_steer_rate", ocp::make_function<1, 1>([=](const auto* a, const double* q, auto* out) {
                     out[0] = q[iqdd] * square(a[0]);
                   }),
                   {input::var(input::kDdelta)});
  // Footprint bounds. The corner (o, c) of the ego rectangle (o ∈ {cg_to_front, −cg_to_rear}
  // along the body, c = ±w/2 across it) lies at l = o cosθ − c sinθ along the path's tangent and
  // e = y + o sinθ + c cosθ beside it; on a reference of curvature κ its Frenet offset is
  //   d_c = e − κ l² / (2 (1 − κ e))   (the path bends under the corner; to second order in l, and
  // slightly outward of the exact value: the safe side; TI's 5.25 m turn moves the front outer
  // corner 0.27 m out). While |θ| < π/2 the outer corner on each side is the one with c of that
  // side, so two rows per side (front and rear corner) bound all four:
  //   y_min − d(o, −w/2) ≤ 0,  d(o, +w/2) − y_max ≤ 0.
  // Smooth, no max; at θ = 0 and κ = 0 each is the centre row with the bound shrunk by w/2.
  const VehicleConfig& veh = c.vehicle;
  const double o_front = veh.cg_to_front();
  const double o_rear = -veh.cg_to_rear();
  const double half_width = 0.5 * veh.width;
  auto bounds = ocp::make_function<4, 6>([=](const auto* a, const double* q, auto* y) {
                     const auto st = sin(a[2]);
                     const auto ct = cos(a[2]);
                     with_curvature(a[0], q + curv, [&](const auto& kappa) {
                       const auto corner = [&](double o, double across) {
                         const auto e = a[1] + o * st + across * ct;
                         if (straight(kappa)) return e;
                         const auto l = o * ct - across * st;
                         return e - kappa * square(l) / (2.0 * frenet_metric(kappa, e));
                       };
                       y[0] = q[iymin] - corner(o_front, -half_width);
                       y[1] = q[iymin] - corner(o_rear, -half_width);
                       y[2] = corner(o_front, half_width) - q[iymax];
                       y[3] = corner(o_rear, half_width) - q[iymax];
                     });
                     y[4] = q[idmin] - a[3];
                     y[5] = a[3] - q[idmax];
                   });
  p.add_inequality("bounds",
                   std::make_shared<StraightFootprintBounds>(
                       std::move(bounds), StraightFootprintBounds::Geometry{curv, iymin, iymax, idmin, idmax,
                                                                            o_front, o_rear, half_width}),
                   {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta), ego::var(ego::kDelta)});
  return iyref;
}

}  // namespace

ocp::Primitive make_lk(const Config& config, double y_ref) {
  ocp::Primitive p(kLk, kLateralGroup);
  const LaneKeepConfig& w = config.lk;
  add_lateral_common(p, config, {w.q_y, w.q_y_dot, w.q_theta, w.q_theta_dot, w.q_delta, w.q_delta_dot}, y_ref);
  return p;
}

ocp::Primitive make_avoid(const Config& config, double x_o, double y_o) {
  ocp::Primitive p(kAvoid, kLateralGroup);
  const AvoidConfig& w = config.avoid;
  // y_ref with q_y = 0: Table I's Avoid; the builder sets q_y once it has chosen a passing side.
  add_lateral_common(p, config, {0.0, w.q_y_dot, w.q_theta, w.q_theta_dot, w.q_delta, w.q_delta_dot}, 0.0);
  const int ixo = p.add_parameter("x_o", x_o);
  const int iyo = p.add_parameter("y_o", y_o);
  const int isize = p.add_parameter("obstacle_size", w.obstacle_size);
  const int imargin = p.add_parameter("margin", w.margin);
  // d_safe^av − ‖c_i − (x_o, y_o)‖ ≤ 0 for each ego circle c_i = (x + o_i cosθ, y + o_i sinθ);
  // d_safe^av = r_ego + size/√2 + margin (the square's circumscribed circle).
  const EgoCircles ego = ego_circles(config);
  // One term "obstacle" with one row per ego circle: the heading's sine and cosine once.
  with_circle_count(ego.count, [&](auto ne) {
    constexpr int kEgo = decltype(ne)::value;
    p.add_inequality("obstacle", ocp::make_function<3, kEgo>([=](const auto* a, const double* q, auto* y) {
                       const auto ct = cos(a[2]);
                       const auto st = sin(a[2]);
                       const double d_safe = ego.radius + q[isize] / std::sqrt(2.0) + q[imargin];
                       for (int i = 0; i < kEgo; ++i) {
                         const auto [cx, cy] = ego.centre(i, a[0], a[1], ct, st);
                         y[i] = d_safe - distance(cx - q[ixo], cy - q[iyo]);
                       }
                     }),
                     {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta)});
  });
  return p;
}

ocp::Primitive make_lc(const Config& config, double y_ref, std::optional<std::string> target_block) {
  ocp::Primitive p(kLc, kLateralGroup);
  const LaneChangeConfig& w = config.lc;
  const int iyref =
      add_lateral_common(p, config, {w.q_y, w.q_y_dot, w.q_theta, w.q_theta_dot, w.q_delta, w.q_delta_dot}, y_ref);
  if (target_block) {
    const int isafe = p.add_parameter("d_safe", w.d_safe);
    const int igate = p.add_parameter("gate_offset", w.gate_offset);
    const int igw = p.add_parameter("gate_width", w.gate_width);
    constexpr double kAheadWidth = 1.0;  // [m] blend of "ahead" around x_pv = x
    // Table I's d_safe^lc − ‖x − x_pv‖ ≤ 0 holds where the ego enters the target lane, not
    // while it waits beside it: a vehicle closing in from behind must pass the ego before it can
    // merge, and the plain row (every stage) would ask the ego to outrun it. The gate
    //   γ(y) = σ((gate_offset − |y − y_ref|) / gate_width)   (≈ 1 in the target lane, ≈ 0 one
    //   lane away) blends the row from −1 − ‖Δx‖/d_safe (inactive) to Table I's, scaled by d_safe:
    //   g = (2γ − 1) − ‖x − x_pv‖ / d_safe ≤ 0;  ‖·‖ and |·| smoothed at 0.
    p.add_inequality("target_distance",
                     ocp::make_function<3, 1>([=](const auto* a, const double* q, auto* y) {
                       const auto lateral = sqrt(square(a[1] - q[iyref]) + square(kDistanceEpsilon));
                       const auto in_lane = logistic((q[igate] - lateral) / q[igw]);
                       const auto ahead = logistic((a[2] - a[0]) / kAheadWidth);
                       const auto gate = ahead + (1.0 - ahead) * in_lane;
                       const auto gap = sqrt(square(a[0] - a[2]) + square(kDistanceEpsilon));
                       y[0] = (2.0 * gate - 1.0) - gap / q[isafe];
                     }),
                     {ego::var(ego::kX), ego::var(ego::kY), *target_block + ".x"});
  }
  return p;
}

}  // namespace mpcb::primitives

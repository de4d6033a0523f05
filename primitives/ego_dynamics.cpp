// Ego dynamics primitives: KBM and DBM (Table I, "Ego Dynamics"). Both bring block "ego" with
// the layout of primitives/ego_state.hpp and share the Frenet kinematics; they differ in how the
// body-frame lateral velocity vy and the yaw rate r evolve.
#include "primitives/detail/math.hpp"
#include "primitives/detail/straight_road_terms.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

namespace {

using namespace detail;  // NOLINT: the smooth math of the terms

std::vector<std::string> ego_variables() { return {ego::kNames.begin(), ego::kNames.end()}; }

/// The car brakes to a standstill but does not reverse (neither does the plant): near v = 0 the
/// speed follows v̇ = max(a, −v/τ), smoothed over kBrakeWidth. Above about 1 m/s (a ≥ a_min)
/// softplus' argument is beyond 40 and v̇ = a, bit for bit. Without it a plan could reverse where
/// the plant stands still with a < 0, and the two never met again (TI seeds 22, 46).
constexpr double kStandstillTime = 0.1;  // τ [s]
constexpr double kBrakeWidth = 0.05;     // [m/s²]
template <class T>
T speed_rate(const T& v, const T& accel) {
  const T brake_limit = -v / kStandstillTime;
  const T z = (accel - brake_limit) / kBrakeWidth;
  // softplus(z) = z there, but brake_limit + w·z would round away from accel: return it as is.
  if (value(z) > kSoftplusLinearFrom) return accel;
  return brake_limit + kBrakeWidth * softplus(z);
}

// The dynamics come in three parts (ocp::StateBlock), each reading only its own arguments, in the
// row order of primitives/ego_state.hpp: x, y, θ | v, a, δ | vy, r. A solver's second order in
// 6, 4 and 4 directions costs about a third of one function in all 10.
static_assert(ego::kX == 0 && ego::kY == 1 && ego::kTheta == 2 && ego::kV == 3 && ego::kA == 4 &&
              ego::kDelta == 5 && ego::kVy == 6 && ego::kR == 7);

/// Rows x, y, θ: the Frenet kinematics. a = x, y, θ, v, vy, r.
ocp::DynamicsPart frenet_part(int curv) {
  auto rows = ocp::make_function<6, 3>([=](const auto* a, const double* q, auto* y) {
    with_curvature(a[0], q + curv, [&](const auto& kappa) {
      const auto fr = frenet_rates(kappa, a[1], a[2], a[3], a[4], a[5]);
      y[0] = fr.s_dot;
      y[1] = fr.y_dot;
      y[2] = fr.theta_dot;
    });
  });
  return {std::make_shared<StraightFrenetRows>(std::move(rows), curv),
          {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta), ego::var(ego::kV),
           ego::var(ego::kVy), ego::var(ego::kR)}};
}

/// Rows v, a, δ: v̇ = a (no reversing), ȧ = u_da, δ̇ = u_ddelta. a = v, a, δ̇, ȧ.
ocp::DynamicsPart actuator_part() {
  return {ocp::make_function<4, 3>([](const auto* a, const double*, auto* y) {
            y[0] = speed_rate(a[0], a[1]);
            y[1] = a[3];
            y[2] = a[2];
          }),
          {ego::var(ego::kV), ego::var(ego::kA), input::var(input::kDdelta), input::var(input::kDa)}};
}

/// The arguments of the rows vy, r: v, δ, vy, r.
std::vector<std::string> lateral_args() {
  return {ego::var(ego::kV), ego::var(ego::kDelta), ego::var(ego::kVy), ego::var(ego::kR)};
}

}  // namespace

ocp::Primitive make_kbm(const Config& config) {
  ocp::Primitive p(kKbm, kEgoModelGroup);
  const int lag = p.add_parameter("lag_time", config.kbm.lag_time);
  const int curv = add_curvature_parameters(p, config);
  const double l_r = config.vehicle.l_r, wheelbase = config.vehicle.wheelbase;
  // Kinematic bicycle (slip β = atan(l_r tanδ / L)) in body-frame components:
  //   vy_kin = v tanβ = v l_r tanδ / L,  r_kin = v tanδ / L  (= V sinβ / l_r with V = v / cosβ).
  // vy and r follow them through a first-order lag of time constant τ = lag_time.
  // a = v, δ, vy, r
  auto lateral = ocp::make_function<4, 2>([=](const auto* a, const double* q, auto* y) {
    const auto r_kin = a[0] * tan(a[1]) / wheelbase;
    const double inv_tau = 1.0 / q[lag];
    y[0] = (l_r * r_kin - a[2]) * inv_tau;
    y[1] = (r_kin - a[3]) * inv_tau;
  });
  p.add_block(kEgoBlock, ego_variables(), {frenet_part(curv), actuator_part(), {lateral, lateral_args()}});
  return p;
}

ocp::Primitive make_dbm(const Config& config) {
  ocp::Primitive p(kDbm, kEgoModelGroup);
  const int floor = p.add_parameter("speed_floor", config.dbm.speed_floor);
  const int floor_width = p.add_parameter("speed_floor_width", config.dbm.speed_floor_width);
  const int curv = add_curvature_parameters(p, config);
  const VehicleConfig veh = config.vehicle;
  // Dynamic bicycle with linear tyres:
  //   α_f = δ − atan((vy + l_f r) / v̄),  α_r = −atan((vy − l_r r) / v̄),  v̄ = smooth max(v, v_floor)
  //   F_f = C_f α_f,  F_r = C_r α_r
  //   v̇y = (F_f cosδ + F_r) / m − v r,   ṙ = (l_f F_f cosδ − l_r F_r) / I_z
  // a = v, δ, vy, r
  auto lateral = ocp::make_function<4, 2>([=](const auto* a, const double* q, auto* y) {
    const auto& v = a[0];
    const auto& vy = a[2];
    const auto& r = a[3];
    const auto v_bar = smooth_floor(v, q[floor], q[floor_width]);
    const auto alpha_f = a[1] - atan((vy + veh.l_f * r) / v_bar);
    const auto alpha_r = -atan((vy - veh.l_r * r) / v_bar);
    const auto force_f = veh.cornering_stiffness_front * alpha_f * cos(a[1]);
    const auto force_r = veh.cornering_stiffness_rear * alpha_r;
    y[0] = (force_f + force_r) / veh.mass - v * r;
    y[1] = (veh.l_f * force_f - veh.l_r * force_r) / veh.yaw_inertia;
  });
  p.add_block(kEgoBlock, ego_variables(), {frenet_part(curv), actuator_part(), {lateral, lateral_args()}});
  return p;
}

}  // namespace mpcb::primitives

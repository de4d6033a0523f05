// Ego dynamics primitives: KBM and DBM (Table I, "Ego Dynamics"). Both bring block "ego" with
// the layout of primitives/ego_state.hpp and share the Frenet kinematics; they differ in how the
// body-frame lateral velocity vy and the yaw rate r evolve.
#include "primitives/detail/math.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

namespace {

using namespace detail;  // NOLINT: the smooth math of the terms

/// The arguments of the ego dynamics: the 8 states, then δ̇ and ȧ.
std::vector<std::string> ego_dynamics_args() {
  std::vector<std::string> args;
  for (int i = 0; i < ego::kSize; ++i) args.push_back(ego::var(i));
  args.push_back(input::var(input::kDdelta));
  args.push_back(input::var(input::kDa));
  return args;
}

std::vector<std::string> ego_variables() { return {ego::kNames.begin(), ego::kNames.end()}; }

constexpr int kArgs = ego::kSize + input::kSize;
constexpr int kUDdelta = ego::kSize + input::kDdelta;
constexpr int kUDa = ego::kSize + input::kDa;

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

/// The rows both models share: Frenet kinematics, v̇ = a (no reversing), ȧ = u_da, δ̇ = u_ddelta.
template <class T>
void common_rows(const T* a, const double* curvature_params, T* y) {
  const FrenetRates<T> fr = frenet_rates(a[ego::kX], a[ego::kY], a[ego::kTheta], a[ego::kV],
                                         a[ego::kVy], a[ego::kR], curvature_params);
  y[ego::kX] = fr.s_dot;
  y[ego::kY] = fr.y_dot;
  y[ego::kTheta] = fr.theta_dot;
  y[ego::kV] = speed_rate(a[ego::kV], a[ego::kA]);
  y[ego::kA] = a[kUDa];
  y[ego::kDelta] = a[kUDdelta];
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
  auto f = ocp::make_function<kArgs, ego::kSize>([=](const auto* a, const double* q, auto* y) {
    common_rows(a, q + curv, y);
    const auto tan_delta = tan(a[ego::kDelta]);
    const auto r_kin = a[ego::kV] * tan_delta / wheelbase;
    const double inv_tau = 1.0 / q[lag];
    y[ego::kVy] = (l_r * r_kin - a[ego::kVy]) * inv_tau;
    y[ego::kR] = (r_kin - a[ego::kR]) * inv_tau;
  });
  p.add_block(kEgoBlock, ego_variables(), f, ego_dynamics_args());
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
  auto f = ocp::make_function<kArgs, ego::kSize>([=](const auto* a, const double* q, auto* y) {
    common_rows(a, q + curv, y);
    const auto& v = a[ego::kV];
    const auto& vy = a[ego::kVy];
    const auto& r = a[ego::kR];
    const auto v_bar = smooth_floor(v, q[floor], q[floor_width]);
    const auto alpha_f = a[ego::kDelta] - atan((vy + veh.l_f * r) / v_bar);
    const auto alpha_r = -atan((vy - veh.l_r * r) / v_bar);
    const auto force_f = veh.cornering_stiffness_front * alpha_f * cos(a[ego::kDelta]);
    const auto force_r = veh.cornering_stiffness_rear * alpha_r;
    y[ego::kVy] = (force_f + force_r) / veh.mass - v * r;
    y[ego::kR] = (veh.l_f * force_f - veh.l_r * force_r) / veh.yaw_inertia;
  });
  p.add_block(kEgoBlock, ego_variables(), f, ego_dynamics_args());
  return p;
}

}  // namespace mpcb::primitives

#pragma once
/// The simulated ego vehicle (the plant). It is deliberately *not* the MPC's prediction model.
///
/// State x = [X, Y, ψ, v, v_y, r, a, δ]: world position of the centre of gravity, yaw, body-frame
/// longitudinal and lateral velocity, yaw rate, longitudinal acceleration (actuator state) and
/// front steering angle (actuator state). The footprint is centred at the centre of gravity
/// (front overhang 1.05 m, rear 0.75 m for the default 4.5 m car with l_f 1.2, l_r 1.5).
///
/// Kinematics:  Ẋ = v cos ψ − v_y sin ψ,  Ẏ = v sin ψ + v_y cos ψ,  ψ̇ = r.
/// Dynamic single track (valid at speed), slip angles and saturating tyres F = μF_z tanh(Cα/μF_z)
/// (linear with stiffness C for small α):
///   α_f = δ − atan2(v_y + l_f r, v),  α_r = −atan2(v_y − l_r r, v),
///   v̇ = a − F_f sin δ / m + v_y r,  v̇_y = (F_f cos δ + F_r)/m − v r,
///   ṙ = (l_f F_f cos δ − l_r F_r)/I_z.
/// Kinematic single track (valid at low speed), L = l_f + l_r, with v_y and r relaxed (τ) onto
/// their kinematic values v_y* = v l_r tan δ / L, r* = v tan δ / L:
///   v̇ = a,  v̇_y = d/dt(v_y*) + (v_y* − v_y)/τ,  ṙ = d/dt(r*) + (r* − r)/τ.
/// Blend: ẋ = λ ẋ_dyn + (1 − λ) ẋ_kin, λ = smoothstep((v − v_kin)/(v_dyn − v_kin)): purely
/// kinematic below v_kin = 1 m/s, purely dynamic above v_dyn = 3 m/s.
/// The vehicle does not reverse: v is held at 0 while braking at standstill.
///
/// Actuators: each control period the command (δ_c, a_c) is saturated to |δ| ≤ δ_max,
/// a ∈ [a_min, a_max] and reached by a constant rate over the period, the rate saturated to
/// |δ̇| ≤ δ̇_max, |ȧ| ≤ ȧ_max. With the runner's command δ_c = δ + u_δ̇ T this is exactly the MPC's
/// input δ̇ = u_δ̇ held for the period whenever the input is within the limits.
/// Integration: classical RK4 with a fixed step (1 ms).

#include <Eigen/Core>

#include "sim/road/geometry.hpp"

namespace mpcb::sim {

struct VehicleParams {
  double length = 4.5, width = 1.8;  ///< footprint [m], centred at the centre of gravity
  double lf = 1.2, lr = 1.5;         ///< CG to front / rear axle [m]
  double mass = 1500.0;              ///< [kg]
  double yaw_inertia = 2250.0;       ///< [kg m²]
  double cf = 80000.0, cr = 80000.0; ///< cornering stiffness front / rear [N/rad]
  double mu = 1.0;                   ///< tyre–road friction (tyre saturation)
  double delta_max = 0.6;            ///< [rad]
  double delta_rate_max = 1.0;       ///< [rad/s]
  double a_min = -8.0, a_max = 3.0;  ///< [m/s²]
  double jerk_max = 15.0;            ///< [m/s³]
  double v_kinematic = 1.0;          ///< below: kinematic model only [m/s]
  double v_dynamic = 3.0;            ///< above: dynamic model only [m/s]
  double relax_time = 0.05;          ///< τ of the kinematic v_y, r relaxation [s]

  double wheelbase() const { return lf + lr; }
  bool operator==(const VehicleParams&) const = default;
};

struct PlantState {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double v = 0.0, vy = 0.0, yaw_rate = 0.0;
  double a = 0.0, delta = 0.0;

  bool finite() const;
};

class Plant {
 public:
  using Vector = Eigen::Matrix<double, 8, 1>;

  explicit Plant(const VehicleParams& params, const PlantState& initial = {});

  /// Sets the command for the next control period of length `period` (see the actuator model).
  void set_command(double delta_cmd, double a_cmd, double period);
  /// One RK4 step of length dt with the current actuator rates.
  void step(double dt);

  const PlantState& state() const { return state_; }
  const VehicleParams& params() const { return params_; }
  OrientedBox footprint() const;
  double delta_rate() const { return delta_rate_; }
  double jerk() const { return jerk_; }

  /// ẋ of the model for state x and actuator rates (exposed for tests).
  Vector derivative(const Vector& x, double delta_rate, double jerk) const;
  static Vector pack(const PlantState& s);
  static PlantState unpack(const Vector& x);

 private:
  VehicleParams params_;
  PlantState state_;
  double delta_rate_ = 0.0, jerk_ = 0.0;
};

}  // namespace mpcb::sim

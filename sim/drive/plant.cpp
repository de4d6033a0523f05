#include "sim/drive/plant.hpp"

#include <algorithm>
#include <cmath>

namespace mpcb::sim {

bool PlantState::finite() const {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw) && std::isfinite(v) &&
         std::isfinite(vy) && std::isfinite(yaw_rate) && std::isfinite(a) && std::isfinite(delta);
}

Plant::Plant(const VehicleParams& params, const PlantState& initial)
    : params_(params), state_(initial) {
  state_.delta = std::clamp(state_.delta, -params_.delta_max, params_.delta_max);
  state_.a = std::clamp(state_.a, params_.a_min, params_.a_max);
}

void Plant::set_command(double delta_cmd, double a_cmd, double period) {
  const VehicleParams& p = params_;
  const double delta_target = std::clamp(delta_cmd, -p.delta_max, p.delta_max);
  const double a_target = std::clamp(a_cmd, p.a_min, p.a_max);
  delta_rate_ = std::clamp((delta_target - state_.delta) / period, -p.delta_rate_max, p.delta_rate_max);
  jerk_ = std::clamp((a_target - state_.a) / period, -p.jerk_max, p.jerk_max);
  if (!std::isfinite(delta_rate_)) delta_rate_ = 0.0;
  if (!std::isfinite(jerk_)) jerk_ = 0.0;
}

Plant::Vector Plant::pack(const PlantState& s) {
  Vector x;
  x << s.x, s.y, s.yaw, s.v, s.vy, s.yaw_rate, s.a, s.delta;
  return x;
}

PlantState Plant::unpack(const Vector& x) {
  return {x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]};
}

Plant::Vector Plant::derivative(const Vector& x, double delta_rate, double jerk) const {
  const VehicleParams& p = params_;
  const double yaw = x[2], v = x[3], vy = x[4], r = x[5], a = x[6], delta = x[7];
  const double L = p.wheelbase();
  Vector dx;
  dx[0] = v * std::cos(yaw) - vy * std::sin(yaw);
  dx[1] = v * std::sin(yaw) + vy * std::cos(yaw);
  dx[2] = r;
  dx[6] = jerk;
  dx[7] = delta_rate;

  // Kinematic single track with relaxation of v_y, r onto their kinematic values.
  const double tan_d = std::tan(delta), cos_d = std::cos(delta);
  // The tyres transmit at most μ·g along the road (no combined slip): on a slippery road the
  // commanded braking is not all there is.
  const double a_road = std::clamp(a, -p.mu * 9.81, p.mu * 9.81);
  const double dv_kin = (v <= 0.0 && a_road < 0.0) ? 0.0 : a_road;  // no reversing
  const double steer_term = dv_kin * tan_d + v * delta_rate / (cos_d * cos_d);
  const double vy_kin = v * p.lr * tan_d / L, r_kin = v * tan_d / L;
  const double dvy_kin = p.lr / L * steer_term + (vy_kin - vy) / p.relax_time;
  const double dr_kin = steer_term / L + (r_kin - r) / p.relax_time;

  // Blend weight of the dynamic model.
  const double xi = std::clamp((v - p.v_kinematic) / (p.v_dynamic - p.v_kinematic), 0.0, 1.0);
  const double lambda = xi * xi * (3.0 - 2.0 * xi);

  double dv = dv_kin, dvy = dvy_kin, dr = dr_kin;
  if (lambda > 0.0) {
    const double g = 9.81;
    const double fzf = p.mass * g * p.lr / L, fzr = p.mass * g * p.lf / L;
    auto tyre = [&](double c, double alpha, double fz) {
      const double fmax = p.mu * fz;
      return fmax * std::tanh(c * alpha / fmax);
    };
    const double alpha_f = delta - std::atan2(vy + p.lf * r, v);
    const double alpha_r = -std::atan2(vy - p.lr * r, v);
    const double ff = tyre(p.cf, alpha_f, fzf), fr = tyre(p.cr, alpha_r, fzr);
    const double dv_dyn = a_road - ff * std::sin(delta) / p.mass + vy * r;
    const double dvy_dyn = (ff * cos_d + fr) / p.mass - v * r;
    const double dr_dyn = (p.lf * ff * cos_d - p.lr * fr) / p.yaw_inertia;
    dv = lambda * dv_dyn + (1.0 - lambda) * dv_kin;
    dvy = lambda * dvy_dyn + (1.0 - lambda) * dvy_kin;
    dr = lambda * dr_dyn + (1.0 - lambda) * dr_kin;
  }
  if (v <= 0.0 && dv < 0.0) dv = 0.0;  // no reversing
  dx[3] = dv;
  dx[4] = dvy;
  dx[5] = dr;
  return dx;
}

void Plant::step(double dt) {
  const Vector x = pack(state_);
  const Vector k1 = derivative(x, delta_rate_, jerk_);
  const Vector k2 = derivative(x + 0.5 * dt * k1, delta_rate_, jerk_);
  const Vector k3 = derivative(x + 0.5 * dt * k2, delta_rate_, jerk_);
  const Vector k4 = derivative(x + dt * k3, delta_rate_, jerk_);
  Vector xn = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  const VehicleParams& p = params_;
  xn[7] = std::clamp(xn[7], -p.delta_max, p.delta_max);
  xn[6] = std::clamp(xn[6], p.a_min, p.a_max);
  if (xn[3] <= 0.0) {
    xn[3] = 0.0;
    xn[4] = 0.0;
    xn[5] = 0.0;
  }
  state_ = unpack(xn);
}

OrientedBox Plant::footprint() const {
  return {Vec2(state_.x, state_.y), state_.yaw, params_.length, params_.width};
}

}  // namespace mpcb::sim

#include "commonroad/ks_feasibility.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sim/road/geometry.hpp"

namespace mpcb::commonroad {

namespace {

using Z = Eigen::Matrix<double, 5, 1>;  // rear axle x, y, δ, v, ψ

/// The model's input constraints (vehiclemodels steering_constraints, acceleration_constraints).
double steering_rate(const VehicleType& t, double delta, double u) {
  if ((delta <= -t.delta_max && u <= 0.0) || (delta >= t.delta_max && u >= 0.0)) return 0.0;
  return std::clamp(u, -t.delta_rate_max, t.delta_rate_max);
}
double acceleration(const VehicleType& t, double v, double u) {
  const double pos_limit = v > t.v_switch ? t.a_max * t.v_switch / v : t.a_max;
  if ((v <= t.v_min && u <= 0.0) || (v >= t.v_max && u >= 0.0)) return 0.0;
  return std::clamp(u, -t.a_max, pos_limit);
}

Z derivative(const VehicleType& t, const Z& z, double u1, double u2) {
  Z d;
  d(0) = z(3) * std::cos(z(4));
  d(1) = z(3) * std::sin(z(4));
  d(2) = steering_rate(t, z(2), u1);
  d(3) = acceleration(t, z(3), u2);
  d(4) = z(3) * std::tan(z(2)) / t.wheelbase();
  return d;
}

Z simulate(const VehicleType& t, Z z, double u1, double u2, double dt) {
  constexpr int kSteps = 20;
  const double h = dt / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    const Z k1 = derivative(t, z, u1, u2);
    const Z k2 = derivative(t, z + 0.5 * h * k1, u1, u2);
    const Z k3 = derivative(t, z + 0.5 * h * k2, u1, u2);
    const Z k4 = derivative(t, z + h * k3, u1, u2);
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return z;
}

Z to_rear_axle(const KsState& s, const VehicleType& t) {
  Z z;
  z << s.x - t.b * std::cos(s.orientation), s.y - t.b * std::sin(s.orientation), s.steering, s.velocity, s.orientation;
  return z;
}

double round4(double v) { return std::round(v * 1e4) / 1e4; }

}  // namespace

std::array<double, 3> transition_error(const KsState& from, const KsState& to, const VehicleType& t, double dt) {
  const Z z0 = to_rear_axle(from, t);
  auto residual = [&](const Eigen::Vector2d& u) {
    const Z z1 = simulate(t, z0, u(0), u(1), dt);
    const double psi = z1(4);
    Eigen::Vector3d r;
    r << z1(0) + t.b * std::cos(psi) - to.x, z1(1) + t.b * std::sin(psi) - to.y, sim::wrap_angle(psi - to.orientation);
    return r;
  };
  const Eigen::Vector2d lo(-t.delta_rate_max, -t.a_max), hi(t.delta_rate_max, t.a_max);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  Eigen::Vector3d r = residual(u);
  for (int it = 0; it < 30 && r.norm() > 1e-10; ++it) {
    Eigen::Matrix<double, 3, 2> J;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d du = u;
      const double h = 1e-6;
      du(j) += h;
      J.col(j) = (residual(du) - r) / h;
    }
    const Eigen::Matrix2d A = J.transpose() * J + 1e-9 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d step = A.ldlt().solve(J.transpose() * r);
    // Backtracking on the projected step.
    double alpha = 1.0;
    bool improved = false;
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector2d cand = (u - alpha * step).cwiseMax(lo).cwiseMin(hi);
      const Eigen::Vector3d rc = residual(cand);
      if (rc.squaredNorm() < r.squaredNorm()) {
        u = cand;
        r = rc;
        improved = true;
        break;
      }
      alpha *= 0.5;
    }
    if (!improved) break;
  }
  return {std::fabs(round4(r(0))), std::fabs(round4(r(1))), std::fabs(round4(r(2)))};
}

FeasibilityReport check_ks_feasibility(const std::vector<KsState>& traj, const VehicleType& t, double dt) {
  FeasibilityReport rep;
  for (std::size_t i = 0; i + 1 < traj.size(); ++i) {
    const auto e = transition_error(traj[i], traj[i + 1], t, dt);
    rep.max_dx = std::max(rep.max_dx, e[0]);
    rep.max_dy = std::max(rep.max_dy, e[1]);
    rep.max_dpsi = std::max(rep.max_dpsi, e[2]);
    if (!(e[0] < 0.02 && e[1] < 0.02 && e[2] < 0.03)) {
      ++rep.infeasible_count;
      if (rep.feasible) rep.first_infeasible = traj[i].time;
      rep.feasible = false;
    }
  }
  return rep;
}

}  // namespace mpcb::commonroad

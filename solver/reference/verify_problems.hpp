#pragma once
/// The problems `mpcb verify` solves with C/GMRES (converged by Newton-GMRES) and with a
/// reference, each built from ocp::Primitive's like any composed problem:
///
/// - "lq": a planar double integrator x = [px, vx, py, vy], u = [ax, ay], quadratic cost. Its
///   exact discrete optimum (Euler, stage cost ℓΔτ) comes from a Riccati recursion.
/// - "lq_equality": the same with the equality ay = c_a ax + c_p px (a multiplier in C/GMRES);
///   closed form by eliminating ay and a Riccati recursion with a cross term.
/// - "bicycle": a kinematic bicycle tracking a straight lane from a 1.5 m offset, with relaxed-
///   barrier speed and steering limits (v ≤ v_max, |δ| ≤ δ_max). Reference: IPOPT.
/// - "obstacle": the bicycle with a pedestrian crossing ahead (a constant-velocity block, so an
///   uncontrolled one) and the distance constraint d_safe − ‖p − p_obs‖ ≤ 0. Reference: IPOPT.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ocp/problem.hpp"
#include "solver/settings.hpp"

namespace mpcb::solver::verify {

/// An optimum known in closed form.
struct ClosedForm {
  double cost = 0.0;
  std::vector<double> inputs;  ///< N × nu
};

struct VerifyProblem {
  std::string name;
  std::string description;
  ocp::Primitive primitive;
  ocp::InputSpace inputs;
  std::vector<double> x0;
  Settings settings;  ///< N, Δτ, barrier and Newton settings used for this problem
  /// The exact optimum, for problems that have one.
  std::function<ClosedForm()> closed_form;
};

/// Data of the linear-quadratic problem: continuous ẋ = A x + B u, ℓ = ½ (xᵀQx + uᵀRu),
/// φ = ½ xᵀ P_f x, and optionally the equality u_1 = c_a u_0 + c_p x_0.
struct LqData {
  double q[4] = {1.0, 0.1, 2.0, 0.1};           ///< diag Q
  double r[3] = {0.05, 0.01, 0.1};              ///< R = [[r0, r1], [r1, r2]]
  double pf[4] = {5.0, 1.0, 5.0, 1.0};          ///< diag P_f
  bool equality = false;
  double c_a = 0.5, c_p = 0.1;
  std::vector<double> x0 = {1.0, 0.0, -0.5, 0.3};
};

VerifyProblem lq_problem(const LqData& data, const std::string& name);
VerifyProblem bicycle_problem();
VerifyProblem obstacle_problem();
/// All of the above, in that order.
std::vector<VerifyProblem> verify_problems();

/// The exact discrete optimum of the LQ problem (Riccati recursion), N stages of Δτ.
ClosedForm lq_riccati(const LqData& data, int steps, double dt);

/// The kinematic bicycle, lane, speed and pedestrian primitives of the nonlinear problems.
ocp::Primitive bicycle_dynamics();
ocp::Primitive lane_tracking(double y_ref, double delta_max);
ocp::Primitive speed_tracking(double v_ref, double v_max);
ocp::Primitive crossing_obstacle(const std::string& block, double d_safe);
ocp::InputSpace bicycle_inputs();

}  // namespace mpcb::solver::verify

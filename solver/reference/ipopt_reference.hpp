#pragma once
/// The reference solver: the same composed, discretised problem solved by IPOPT (Debian's
/// coinor-libipopt-dev 3.11) in an independent *full-space* formulation, sharing no adjoint code
/// with C/GMRES:
///
///   variables  w = (u_0, x_1, u_1, x_2, …, u_{N−1}, x_N)   (controlled states only, see below)
///   min        Σ_{k<N} (ℓ(z_k) + Σ_i ψ(g_i(z_k))) Δτ + φ(x_N)
///   s.t.       x_{k+1} − x_k − f(z_k) Δτ = 0,   h(z_k) = 0,   k = 0 … N−1,   x_0 = x(t) fixed.
///
/// The inequalities are kept as the *same relaxed barrier in the cost* as C/GMRES uses (not as
/// IPOPT constraints), so both solve exactly the same problem and their optima agree to solver
/// tolerance. Uncontrolled blocks (dynamics that read no input) are fixed data: their trajectory
/// is simulated once from x_0 and they are not variables. Gradients and constraint Jacobians are
/// exact (the problem's forward-mode AD; sparsity from dynamics_row_args/equality_row_args); the
/// Hessian of the Lagrangian is block diagonal by stage and computed by central differences of
/// those exact stage gradients (it only steers IPOPT's Newton steps; the optimum it converges to
/// is fixed by the exact gradients).

#include <span>
#include <string>
#include <vector>

#include "ocp/problem.hpp"

namespace mpcb::solver {

struct ReferenceSettings {
  int steps = 300;   ///< N
  double dt = 0.01;  ///< Δτ
  double barrier_weight = 1e-2;
  double barrier_relaxation = 1e-2;
  double tolerance = 1e-10;  ///< IPOPT tol (also dual_inf_tol ×100, constr_viol_tol)
  int max_iterations = 500;
  int print_level = 0;
  /// Relative step of the central differences of the stage gradients (Hessian).
  double hessian_step = 1e-5;
};

struct ReferenceResult {
  bool converged = false;
  std::string status;
  double objective = 0.0;
  std::vector<double> inputs;  ///< N × nu
  std::vector<double> states;  ///< (N + 1) × nx, all blocks
  int iterations = 0;
  double solve_time_us = 0.0;  ///< time of IpoptApplication::OptimizeTNLP alone
};

/// Solves from x0, starting from `initial_inputs` (N × nu; zero if empty) and the states they
/// simulate to.
ReferenceResult solve_reference(const ocp::Problem& problem, const ReferenceSettings& settings,
                                std::span<const double> x0,
                                std::span<const double> initial_inputs = {});

}  // namespace mpcb::solver

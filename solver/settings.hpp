#pragma once
/// Settings of the C/GMRES solver (Ohtsuka 2004) for a composed problem. A plain struct with
/// defaults; validate() is called when a solver is built and throws std::invalid_argument
/// "[mpcb::solver::Settings] …" naming the field.

#include <vector>

#include "ocp/problem.hpp"

namespace mpcb::solver {

struct Settings {
  // --- discretisation ----------------------------------------------------------------------
  /// N, the number of stages of the horizon (paper: 300).
  int steps = 300;
  /// Final stage length Δτ_f = T_f / N (paper: 0.01 s, T_f = 3 s).
  double dt = 0.01;
  /// α of the growing horizon T(t) = T_f (1 − e^{−α (t − t_0)}), t_0 the time of initialize();
  /// Δτ(t) = T(t) / N. 0 keeps the horizon at its final length T_f from the start.
  double horizon_growth = 0.0;

  // --- continuation ------------------------------------------------------------------------
  /// ζ of the stabilised continuation dF/dt = −ζ F (1/s). Typically 1/sampling_period.
  double zeta = 100.0;
  /// Sampling period Δt of update(): U ← U + Δt·U̇.
  double sampling_period = 0.01;
  /// GMRES iterations per update (k_max).
  int kmax = 10;
  /// How an update forms F_x ẋ + F_t (F_U v is exact either way: a product with the stored
  /// linearisation). kLinearized: from the linearisation at (U, x, t) as well, in the same sweep
  /// as F_U U̇: exactly for the controlled states (δx_0 = ẋ), and for the terms that read the
  /// agents' predicted states by a difference of those terms' gradients alone (their states moved
  /// by h ẋ); no second evaluation of the whole problem. It falls back to kDifference when the
  /// horizon grows (F_t ≠ 0) or an agent's state enters F other than through costs and
  /// inequalities (a controlled block's dynamics, an equality).
  /// kDifference: (F(U, x + h ẋ, t + h) − F(U, x, t)) / h, a second evaluation.
  enum class StateDerivative { kLinearized, kDifference };
  StateDerivative state_derivative = StateDerivative::kLinearized;
  /// h of the differences above.
  double difference_step = 1e-8;
  /// The curvature of the inequality rows in F_U: exact (ψ'' ∇g∇gᵀ + ψ' ∇²g) or Gauss–Newton
  /// (without ψ' ∇²g: positive semidefinite, and the rows are differentiated once only, ≈ 30 %
  /// faster at nx = 32). F itself, and so the solution, is the same either way; only the steps
  /// differ. Gauss–Newton steps track a lane change beside traffic worse (docs/solver.md).
  ocp::ConstraintCurvature constraint_curvature = ocp::ConstraintCurvature::kExact;

  // --- relaxed logarithmic barrier for g ≤ 0 -----------------------------------------------
  /// r of ψ(g) = −r ln(−g) (the weight of the barrier in the stage cost).
  double barrier_weight = 1e-2;
  /// δ: below −g = δ the barrier continues as a quadratic (finite, C², defined for g ≥ 0).
  double barrier_relaxation = 1e-2;
  /// Input bounds |u_i| ≤ input_bounds[i] (the actuators' rate limits the plant saturates),
  /// posed as the rows ±u_i / input_bounds[i] − 1 ≤ 0 under the same relaxed barrier at every
  /// stage. Empty: no bounds; otherwise one entry per input, each > 0 (infinity: unbounded).
  /// They belong to the solver, not to a primitive (Table I's problems have g on states only):
  /// a plan whose inputs the plant clips is a prediction the continuation cannot track.
  std::vector<double> input_bounds;

  // --- Newton-GMRES (initialisation and problem switches) ----------------------------------
  /// Stop when ‖F‖ ≤ newton_tolerance (2-norm over all stages).
  double newton_tolerance = 1e-8;
  int newton_max_iterations = 50;
  /// Krylov dimension of one Newton step (restarted over Newton iterations).
  int newton_kmax = 50;
  /// Relative tolerance of the GMRES solve of each Newton step taken while running (problem
  /// switches, task changes, recovery, restart): an inexact Newton step ‖F_U d + F‖ ≤ η ‖F‖ that
  /// stops before newton_kmax when η is met. initialize() always solves to 1e-6.
  double newton_forcing = 1e-6;
  /// Newton-GMRES iterations run by the first update() after switch_problem() (0: none).
  int switch_newton_iterations = 2;
  /// The Newton iterations a running controller asks for (switches, task changes, recovery,
  /// restart) stop once ‖F‖ is at or below this (0: they run all their iterations, down to
  /// newton_tolerance): from there the continuation tracks the optimum by itself, and a vehicle
  /// entering the observation radius far away barely moves F.
  double newton_settled_residual = 0.0;

  // --- recovery ----------------------------------------------------------------------------
  /// An update that starts with ‖F‖ above this first runs recovery_newton_iterations
  /// Newton-GMRES iterations, then the continuation step from there (0: never). The continuation
  /// dF/dt = −ζF assumes F small; after a jump of the optimum (a constraint becoming active, the
  /// plant clipping an input) it can diverge instead.
  double recovery_residual = 0.0;
  int recovery_newton_iterations = 2;
  /// An update whose ‖F‖ is still above this after the recovery restarts (0: never): the
  /// iterate is replaced by the cheapest (by the cost J, barrier included) of itself, the previous
  /// solution shifted by one stage and zero inputs, U̇ is cleared, and restart_newton_iterations
  /// Newton-GMRES iterations (descent on J) run from there. A continuation that lost the optimum
  /// (it vanished, or jumped to another side of an obstacle) starts again from a plan that is
  /// at least no worse, instead of the shifted copy of a diverged one.
  double restart_residual = 0.0;
  int restart_newton_iterations = 5;
  /// Above this ‖F‖ (after the recovery and any restart) the update's correction −ζF is
  /// line-searched (0: never): with ζΔt = 1 it is a full Newton step, which far from the optimum
  /// can multiply F (10³ → 10⁷ in a cycle). The predictor part (F_U d = −F_U U̇_prev − F_x ẋ) and
  /// the correction are solved apart (k_max products more), and the first share of 1, ½, ¼ of
  /// the correction whose step does not raise ‖F‖ at the predicted state is kept, else none (one
  /// plain evaluation per trial, within evaluation_budget).
  double correction_residual = 0.0;

  // --- bounded work per update -------------------------------------------------------------
  /// At most this many evaluations (sweeps over the horizon that evaluate every term: F, F with
  /// its linearisation, or the cost J) in one update(), Newton iterations of switches, task
  /// changes, recoveries and restarts included; 0: unbounded. The update's own continuation step
  /// takes 2; Newton iterations that do not fit are left for the following updates (switches,
  /// task changes) or run again when the residual still asks for them (recovery, restart).
  /// Jacobian products (matrix sweeps, no term evaluated) are bounded by the Krylov dimensions:
  /// kmax + 1 per update and newton_kmax per Newton iteration. initialize() is not bounded:
  /// it is the cold start before the controller engages.
  int evaluation_budget = 0;

  /// Threads of one evaluation: 1, or 2 (the stage terms of each half of the horizon on their
  /// own core; results bit-identical to 1 thread). A batch run that already drives one drive
  /// per core gains nothing from 2.
  int threads = 1;

  // --- failure detection -------------------------------------------------------------------
  /// An update whose ‖F‖ is not finite or above this is a failure: the solver falls back to the
  /// previous solution shifted by one stage and reports Status::kFailed.
  double failure_residual = 1e6;

  /// Throws std::invalid_argument("[mpcb::solver::Settings] <field> …") on the first bad field.
  void validate() const;
};

}  // namespace mpcb::solver

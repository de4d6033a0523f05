#pragma once
/// Settings of the C/GMRES solver (Ohtsuka 2004) for a composed problem. A plain struct with
/// defaults; validate() is called when a solver is built and throws std::invalid_argument
/// "[mpcb::solver::Settings] …" naming the field.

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
  /// h of the forward differences: F_U v ≈ (F(U + h v) − F(U)) / h, and the same h in x and t.
  double difference_step = 1e-8;

  // --- relaxed logarithmic barrier for g ≤ 0 -----------------------------------------------
  /// r of ψ(g) = −r ln(−g) (the weight of the barrier in the stage cost).
  double barrier_weight = 1e-2;
  /// δ: below −g = δ the barrier continues as a quadratic (finite, C², defined for g ≥ 0).
  double barrier_relaxation = 1e-2;

  // --- Newton-GMRES (initialisation and problem switches) ----------------------------------
  /// Stop when ‖F‖ ≤ newton_tolerance (2-norm over all stages).
  double newton_tolerance = 1e-8;
  int newton_max_iterations = 50;
  /// Krylov dimension of one Newton step (restarted over Newton iterations).
  int newton_kmax = 50;
  /// Newton-GMRES iterations run by the first update() after switch_problem() (0: none).
  int switch_newton_iterations = 2;

  // --- failure detection -------------------------------------------------------------------
  /// An update whose ‖F‖ is not finite or above this is a failure: the solver falls back to the
  /// previous solution shifted by one stage and reports Status::kFailed.
  double failure_residual = 1e6;

  /// Throws std::invalid_argument("[mpcb::solver::Settings] <field> …") on the first bad field.
  void validate() const;
};

}  // namespace mpcb::solver

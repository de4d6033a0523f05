#pragma once
/// Single-shooting C/GMRES (Ohtsuka 2004) for a composed problem ocp::Problem, without code
/// generation: the problem is whatever primitive set was composed at run time.
///
/// Discretised problem (Euler, N stages of Δτ, z_k = [x_k; u_k]):
///
///   min_U  J = Σ_{k<N} (ℓ(z_k) + Σ_i ψ(g_i(z_k))) Δτ + φ(x_N)
///   s.t.   x_{k+1} = x_k + f(z_k) Δτ,  x_0 = x(t),  h(z_k) = 0,
///
/// with ψ the relaxed barrier (relaxed_barrier.hpp). Unknowns, one contiguous vector, stage by
/// stage: U = (w_0 … w_{N−1}), w_k = [u_k; ν_k] (ν_k the multipliers of h at stage k).
/// Discrete Hamiltonian H_k = ℓ + Σψ(g) + λ_{k+1}ᵀ f + ν_kᵀ h. The optimality residual
///
///   F(U, x, t) = (F_0 … F_{N−1}),  F_k = [∂H_k/∂u_k; h(z_k)],
///
/// is computed by a forward sweep (x_k, the linearisation of f and ∇(ℓ + Σψ + νᵀh) at each
/// stage, kept) and a backward sweep λ_N = φ_x(x_N), λ_k = λ_{k+1} + H_x Δτ. F_k's first part is
/// ∂J/∂u_k / Δτ, so F = 0 is exactly the stationarity of the discretised problem that the IPOPT
/// reference solves.
///
/// Continuation: instead of solving F = 0 at each time, U̇ is chosen so that dF/dt = −ζ F:
///   F_U U̇ = −ζ F − F_x ẋ − F_t.
/// The evaluation of F at (U, x, t) also linearises: it keeps per stage ∂f/∂z, the Hessian of
/// H_k and ∂h/∂z (controlled coordinates), so that F_U v is two matrix sweeps, exact, with no
/// term evaluated (jacobian_product). F_x ẋ comes from the same linearisation, in the sweep of
/// F_U U̇_prev (Settings::StateDerivative::kLinearized): the controlled states enter it as
/// δx_0 = ẋ, exactly; the agents' states (uncontrolled, predicted from x) move every stage term
/// that reads them, taken as the difference of those terms' gradients with the agents'
/// predictions started from x₁ = x + h ẋ:
///   r₀ = −ζ F − [F_U U̇_prev + F_x ẋ]
/// (the terminal cost's gradient, which may read an agent, e.g. a lead's gap, likewise).
/// Where that does not hold (a growing horizon, F_t ≠ 0; an agent's state read by a controlled
/// block's dynamics or an equality), or with StateDerivative::kDifference, F_x ẋ + F_t is one
/// forward difference of step h (t₁ = t + h): r₀ = −ζ F − (F(U, x₁, t₁) − F(U, x, t)) / h −
/// F_U U̇_prev. GMRES (k_max iterations) solves F_U d = r₀, U̇ ← U̇_prev + d, U ← U + Δt U̇. One
/// update costs one linearising evaluation (two with the difference) and k_max + 1 products;
/// Newton iterations (switches, recovery, restart) add theirs within Settings::evaluation_budget.
///
/// Uncontrolled blocks (their dynamics read no input, e.g. constant-velocity agents) do not
/// depend on U: they are propagated once per initial state (for x, and for x₁ where F_x ẋ needs
/// them moved) and carry no costate. Equality constraints must read an input (∂h/∂u of full row rank), as
/// single shooting requires; the constructor and switch_problem() check it.
///
/// No allocation happens in initialize(), update() or switch_problem() once a problem of the
/// same sizes (or larger) has been seen: workspaces only grow.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "ocp/problem.hpp"
#include "solver/gmres.hpp"
#include "solver/relaxed_barrier.hpp"
#include "solver/settings.hpp"
#include "solver/detail/stage_worker.hpp"

namespace mpcb::solver {

enum class Status {
  kOk,
  /// ‖F‖ not finite or above Settings::failure_residual, or U became non-finite. Fallback: the
  /// previous solution shifted by one stage (u_k ← u_{k+1}, last stage repeated), U̇ = 0.
  kFailed,
};
const char* to_string(Status s);

struct UpdateReport {
  /// ‖F(U, x, t)‖ (2-norm over all stages) of the solution held when the update started, at the
  /// state and time given: the optimality residual the controller tracks. Computed anyway by the
  /// update, so it costs nothing.
  double residual = 0.0;
  int gmres_iterations = 0;
  /// Newton-GMRES iterations run first (after a problem switch, a recovery or a restart).
  int newton_iterations = 0;
  /// The update restarted from the cheapest of its candidate plans (Settings::restart_residual).
  bool restarted = false;
  /// Work done: evaluations (sweeps evaluating every term: F, F with its linearisation, the
  /// cost J) and Jacobian products (matrix sweeps). Settings::evaluation_budget bounds the first.
  int evaluations = 0;
  int products = 0;
  /// Newton iterations scheduled (switch, task change) that did not fit the budget and wait for
  /// the next updates.
  int newton_deferred = 0;
  /// The share of the correction −ζF the step kept: 1, or (‖F‖ above
  /// Settings::correction_residual) the first of 1, ½, ¼ that did not raise ‖F‖, else 0.
  double correction = 1.0;
  double time_us = 0.0;
  Status status = Status::kOk;
};

struct InitializeReport {
  double residual = 0.0;  ///< ‖F‖ at the end
  int newton_iterations = 0;
  int gmres_iterations = 0;  ///< total over the Newton iterations
  double time_us = 0.0;
  bool converged = false;  ///< residual ≤ Settings::newton_tolerance
  Status status = Status::kOk;
  int evaluations = 0, products = 0;  ///< work done, as UpdateReport's
  /// Iterations not run because the evaluation budget ran out.
  int iterations_left = 0;
};

class CGMRES {
 public:
  /// Keeps a reference to `problem` (it must outlive the solver or the next switch_problem()).
  /// Throws std::invalid_argument on bad settings or an equality row that reads no input.
  CGMRES(const ocp::Problem& problem, const Settings& settings);
  /// Holds a reference to its problem and (with Settings::threads = 2) a thread working on its
  /// buffers: neither copyable nor movable (hold it by pointer to pass it around).
  CGMRES(const CGMRES&) = delete;
  CGMRES& operator=(const CGMRES&) = delete;

  /// Newton-GMRES on F(U, x0, t) = 0 from the current U (zero at first) until
  /// ‖F‖ ≤ newton_tolerance or newton_max_iterations. Globalised: without equalities the merit is
  /// the cost J (Armijo backtracking) and steps solve (F_U + μI) d = −F with μ raised whenever d
  /// is no descent direction or the line search fails (Levenberg–Marquardt), μ → 0 near the
  /// optimum; with equalities the merit is ‖F‖. Resets U̇ = 0 and sets t₀ of the growing
  /// horizon to t.
  InitializeReport initialize(double t, std::span<const double> x0);
  /// Up to `iterations` Newton-GMRES iterations (no reset of U̇, no change of t₀), each step
  /// solved to the relative tolerance newton_forcing, now and unbounded by the budget.
  InitializeReport newton(double t, std::span<const double> x0, int iterations);
  /// Schedules `iterations` Newton-GMRES iterations for the next update()s (as a switch does),
  /// run within Settings::evaluation_budget: the way a controller asks for them in real time.
  void schedule_newton(int iterations) { pending_newton_ += std::max(0, iterations); }
  /// Forgets the plan: U ← 0 (inputs and multipliers, the point a cold start begins from),
  /// U̇ ← 0, and `iterations` Newton-GMRES iterations scheduled as by schedule_newton(). For a
  /// continuation settled on a stationary point its controller knows to be poor.
  void discard_plan(int iterations);

  /// One continuation step at time t and measured state x0 (size nx of the current problem).
  UpdateReport update(double t, std::span<const double> x0);

  /// Goes on with another composed problem (a primitive added or removed, a dynamics swapped)
  /// with the same input space: U is kept, multipliers of equality rows follow their member
  /// primitive (matched by name and row count; new ones start at 0), U̇ is mapped the same way,
  /// and the next update() first runs Settings::switch_newton_iterations Newton-GMRES iterations.
  void switch_problem(const ocp::Problem& problem);

  /// ‖F(U, x0, t)‖ of the current solution (one evaluation).
  double residual_norm(double t, std::span<const double> x0);
  /// F(U, x0, t) of the current solution into F (num_unknowns() entries), and the linearisation
  /// at that point that jacobian_product() multiplies (update() and the Newton steps make the
  /// same one internally).
  void linearize(double t, std::span<const double> x0, std::span<double> F);
  /// out = F_U v, exact, at the last linearisation (v and out: num_unknowns() entries).
  void jacobian_product(std::span<const double> v, std::span<double> out);

  /// u_0 to apply until the next update: the first input of the plan at the last update's state
  /// x(t), after its Newton iterations and before its continuation step moved U on to t + Δt.
  /// The continuation step predicts x(t + Δt) = x + Δt f(x, u_0) with exactly this input; the
  /// moved plan's u_0 differs by Δt u̇_0, and the problem is so sensitive to the initial steering
  /// angle that applying that one made ‖F‖ jump by 10–10³ in fast manoeuvres (docs/solver.md).
  std::span<const double> input() const { return {applied_.data(), static_cast<std::size_t>(nu_)}; }
  /// The unknowns U = (w_0 … w_{N−1}), w_k = [u_k; ν_k].
  std::span<const double> solution() const { return {u_.data(), static_cast<std::size_t>(n_)}; }
  /// Writable, to set an initial guess before initialize().
  std::span<double> solution() { return {u_.data(), static_cast<std::size_t>(n_)}; }
  /// u_k of stage k.
  std::span<const double> input(int k) const {
    return {u_.data() + static_cast<std::ptrdiff_t>(k) * nw_, static_cast<std::size_t>(nu_)};
  }
  /// Copies the inputs (N × nu, stage by stage) into `out`.
  void inputs(std::span<double> out) const;
  /// The stage vectors z_k = [x_k; u_k] (N + 1 rows of nz, the input part of row N unused) of the
  /// last evaluation at the measured state: the predicted trajectory of every block.
  std::span<const double> trajectory() const {
    return {z_[0].data(), static_cast<std::size_t>((steps_ + 1) * nz_)};
  }

  int num_unknowns() const { return n_; }
  int steps() const { return steps_; }
  /// Δτ(t) of the (possibly growing) horizon.
  double stage_dt(double t) const;
  const Settings& settings() const { return settings_; }
  const ocp::Problem& problem() const { return *problem_; }
  const RelaxedBarrier& barrier() const { return barrier_; }

 private:
  /// Newton-GMRES with steps solved to the relative tolerance `forcing`, stopping before an
  /// iteration that might exceed `max_evaluations` evaluations in all (< 0: no limit).
  /// `linearized`: slot 0 already holds the linearisation at (U, x0). On return it holds the
  /// one at the final U (what update() continues from).
  InitializeReport newton(double t, std::span<const double> x0, int iterations, double forcing,
                          double tolerance, int max_evaluations, bool linearized);
  /// Where the Newton iterations of a running controller (switches, task changes, recovery,
  /// restart) stop: the continuation tracks the rest.
  double running_tolerance() const {
    return std::max(settings_.newton_tolerance, settings_.newton_settled_residual);
  }
  /// Sizes and index lists of the current problem; grows workspaces.
  void adopt(const ocp::Problem& problem);
  /// Row 0 of slot s ← x0; uncontrolled states of rows 1…N by Euler steps of Δτ.
  void prepare_slot(int slot, const double* x0, double dtau);
  /// F(U, slot): forward and backward sweep. U has n_ entries, F gets n_. With `linearize`, also
  /// the stage derivatives that jacobian_product() multiplies (A_k, Q_k, ∂h/∂z, ∇²φ).
  void residual(const double* U, int slot, double dtau, double* F, bool linearize = false);
  /// out = F_U v, exactly, at the point of the last residual(…, linearize = true): a forward
  /// sweep δx_{k+1} = δx_k + Δτ A_k δz_k and a backward sweep of δλ through Q_k and A_kᵀ; matrix
  /// arithmetic on stored stage derivatives, no term evaluated. With `dx0` (nxc, controlled
  /// coordinates) the sweep starts from δx_0 = dx0 instead of 0, `source` (N × nzc) is added to
  /// each stage's Q_k δz_k and `terminal_source` (nxc) to δλ_N: out = F_U v + F_x δx + (the
  /// gradients' own change).
  void jacobian_product(const double* v, double* out, const double* dx0 = nullptr,
                        const double* source = nullptr, const double* terminal_source = nullptr);
  /// out = F_U U̇ + F_x ẋ from the linearisation at slot 0 (Settings::StateDerivative): `xdot`
  /// (nx) = f(x, u_0); the agents' motion from prepare_agent_tangent(), the change of the stage
  /// terms reading them from the linearisation.
  void linearized_state_derivative(const double* udot, const double* xdot, double h, double* out);
  /// The agents' predicted motion per stage as x moves along ẋ (uncontrolled states only):
  /// (prediction from x + h ẋ − prediction from x) / h, slots 1 and 0 prepared for them. The
  /// linearisations of the update that follows differentiate the stage terms along it.
  void prepare_agent_tangent(std::span<const double> x0, double h, double dtau);
  /// ẋ = f(x, u_0) into xdot_ and x₁ = x + h ẋ into x1_.
  void state_rate(std::span<const double> x0, double h);
  /// J(U) of the discretised problem (forward sweep only), for the Newton line search.
  double cost(const double* U, int slot, double dtau);
  /// The Newton line search's merit at x0 (slot 0 prepared): J without equalities, else ‖F‖.
  double merit(const double* U, double dtau);
  /// Settings::restart_residual: the cheapest candidate plan, U̇ = 0, then Newton-GMRES.
  InitializeReport restart(double t, std::span<const double> x0, double dtau, int max_evaluations);
  /// U_prev shifted by one stage, the last stage repeated, into out (n_ entries).
  void shift_previous_into(double* out) const;
  /// The failed update's plan: U_prev shifted (zeros if not finite), U̇ = 0; input() its u_0.
  void fallback();
  /// The relaxed barrier of Settings::input_bounds: slopes added to ∇_u, and values.
  void add_input_bound_slopes(const double* u, double* grad_u) const;
  double input_bound_values(const double* u) const;
  /// Their curvatures added to the input diagonal of a stage's Q (nzc × nzc).
  void add_input_bound_curvatures(const double* u, double* Q) const;
  static double norm(const double* v, int n);

  const ocp::Problem* problem_ = nullptr;
  Settings settings_;
  RelaxedBarrier barrier_;
  Gmres gmres_;
  StageWorker worker_;

  int steps_ = 0, nx_ = 0, nu_ = 0, nz_ = 0, nh_ = 0, nw_ = 0, n_ = 0, packed_ = 0;
  int nxc_ = 0, nzc_ = 0;  ///< controlled states; controlled states and inputs
  double t0_ = 0.0;
  bool t0_set_ = false;
  int pending_newton_ = 0;
  long evaluations_ = 0, products_ = 0;  ///< running counts of the work done

  std::vector<int> controlled_, uncontrolled_;  ///< state indices
  std::vector<double> input_scale_;  ///< 1 / input_bounds[i] (0: unbounded); empty: none
  std::vector<double> u_, udot_, u_prev_, u_trial_, old_u_, old_udot_;
  std::vector<double> applied_;  // input(): u_0 at the last update's state (nu entries)
  std::vector<double> f0_, f1_, f2_, r0_, d_, dc_;
  std::vector<double> z_[2];  ///< stage vectors per initial state (slot 0: x, slot 1: x₁)
  std::vector<double> lin_;   ///< packed dynamics linearisation, N × packed_
  std::vector<double> grad_;  ///< ∇_z(ℓ + Σψ + νᵀh), N × nz
  std::vector<double> fbuf_, lambda_, tmp_, x1_, xdot_, gbuf_;
  // StateDerivative::kLinearized: whether the problem allows it, and whether a stage term reads
  // an agent; the agents' motion per stage (N + 1 × nz, zero but in the agents' states) and
  // whether the current update's is there; the stage terms' gradients' derivative along it (N ×
  // nz, made by the linearisation) and in the controlled coordinates (N × nzc); the terminal
  // cost's (nxc) and ẋ of the controlled states (nxc).
  bool linearized_state_derivative_ = false;
  bool stage_terms_read_agents_ = false, agent_tangent_ready_ = false;
  std::vector<double> agent_tangent_, tangent_gradient_, source_, terminal_source_, dx0_;
  // The linearisation (controlled coordinates, problem.controlled_positions()): per stage
  // M_k = I + Δτ ∂f/∂x by rows then B_kᵀ = (∂f/∂u)ᵀ (a_, nxc × nzc), M_k by columns (at_),
  // Q_k = ∇²H_k (nzc × nzc), ∂h/∂z (nh × nzc); ∇²φ (nzc × nzc); the costates λ_{k+1} that weight
  // ∇²f; and the products' scratch.
  std::vector<double> a_, at_, q_, hz_, q_terminal_, costate_, dz_, qdz_, dx_, dlambda_, dq_;
  /// Where the packed linearisation's entries go in ∂f/∂z (controlled coordinates), per problem.
  std::vector<ocp::Problem::PackedEntry> packed_layout_;
  double linearized_dtau_ = 0.0;

  /// Equality rows of each member, to map multipliers across switches.
  struct MemberRows {
    std::size_t name_hash = 0;
    int offset = 0, count = 0;
  };
  std::vector<MemberRows> members_, members_next_;
};

}  // namespace mpcb::solver

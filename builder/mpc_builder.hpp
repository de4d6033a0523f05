#pragma once
/// The MPC Builder facade a planner calls every control cycle (paper, Fig. "System overview"):
///
///   observation + task command → Aggregator → primitive set → Composer (⊕, cached) → problem O_t
///   → C/GMRES → input (δ̇, ȧ) and the predicted trajectory of every block.
///
/// Per cycle the binding of each primitive instance (builder/primitive_type.hpp) writes its
/// parameters of the (possibly cached) problem from the observation and the task — references,
/// observed agent headings and sizes, obstacle position, road bounds, the curvature of the
/// reference line — and the initial state of the blocks it brings. When the set changes shape the
/// solver switches problems and keeps its solution (no restart from zero).
///
/// The driving library (builder/driving/) is registered at construction; a user adds primitive
/// types to pool() and their selection rules to aggregator() before the first cycle.

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "builder/aggregator.hpp"
#include "builder/composer.hpp"
#include "builder/gap_acceptance.hpp"
#include "builder/minimal_risk.hpp"
#include "builder/observation.hpp"
#include "builder/plan_check.hpp"
#include "builder/primitive_pool.hpp"
#include "builder/stall_watch.hpp"
#include "builder/task_command.hpp"
#include "primitives/config.hpp"
#include "solver/cgmres.hpp"
#include "solver/settings.hpp"

namespace mpcb::builder {

/// The solver settings the builder starts from: solver::Settings' defaults with the recovery on
/// (‖F‖ > 100: one Newton-GMRES iteration before the continuation step, the next cycle another
/// while ‖F‖ stays above; two per cycle made the p99 of the cycles' solve times; every Newton iteration
/// while running stops at ‖F‖ ≤ 1, docs/solver.md), the restart (still
/// above 1e4: from the cheapest candidate plan, five Newton-GMRES iterations), the correction −ζF
/// line-searched while ‖F‖ stays above 100 after those, and inexact Newton
/// steps while running (η = 0.1: a step stops GMRES at a tenth of ‖F‖ instead of running all
/// newton_kmax = 50 iterations; docs/tuning.md §6), four Newton iterations after a problem switch
/// (two left a lane change's first second diverged in a third of the AL drives: docs/results.md),
/// and at most 12 evaluations per control cycle (the continuation step's 2, a recovery's
/// Newton iteration and a restart; docs/solver.md).
inline solver::Settings default_builder_solver_settings() {
  solver::Settings s;
  s.switch_newton_iterations = 4;
  s.newton_settled_residual = 1.0;
  s.recovery_residual = 100.0;
  s.recovery_newton_iterations = 1;
  s.restart_residual = 1e4;
  s.restart_newton_iterations = 5;
  s.correction_residual = 100.0;
  s.newton_forcing = 0.1;
  s.evaluation_budget = 12;
  return s;
}

struct MpcBuilderSettings {
  primitives::Config primitives;  ///< weights, limits, horizon (config/default.yaml)
  AggregatorSettings aggregator;
  GapAcceptanceSettings gap_acceptance;  ///< conflict zones, lane changes (builder/gap_acceptance.hpp)
  /// steps and dt are taken from primitives.horizon; empty input_bounds from primitives.limits
  /// (|δ̇| ≤ ddelta_max, |ȧ| ≤ jerk_max, the plant's saturation).
  solver::Settings solver = default_builder_solver_settings();
  /// Newton-GMRES iterations run before the continuation update when the task command changes
  /// a reference (d_ref, v_ref, gap, s_stop) or its kind while the problem stays the same: a
  /// step in a parameter is a step in F that the continuation dF/dt = −ζF would only track out
  /// over several ζ⁻¹ (0: none). Problem switches use solver.switch_newton_iterations.
  int task_change_newton_iterations = 2;
  /// When a plan is trusted, and what is applied when it is not (docs/builder.md).
  PlanCheckSettings plan_check;
  MinimalRiskSettings minimal_risk;
  /// When a plan that stands against a constant-speed task is discarded (builder/stall_watch.hpp).
  StallWatchSettings stall_watch;
};

/// The settings the builder's solver runs with: settings.solver with N and Δτ of
/// primitives.horizon and, when it has none, the input bounds of primitives.limits.
solver::Settings solver_settings(const MpcBuilderSettings& settings);

/// The predicted trajectory of one block: its state at stages 0 … N.
struct PredictedBlock {
  std::string block;  ///< "ego", "pv/0", …
  int track_id = -1;  ///< observed agent id; -1 for the ego
  int offset = 0;     ///< first state index in the problem's x
  int size = 0;
};

struct StepResult {
  double ddelta = 0.0, da = 0.0;  ///< the input to apply: δ̇, ȧ
  int state_dim = 0;
  std::string set_summary;        ///< "{DBM, LC, CS, PV×3}"
  std::string signature;          ///< the Composer's key
  bool composed_now = false;      ///< the set's problem was built this cycle (first time seen)
  bool switched = false;          ///< the problem differs from the previous cycle's
  bool yielding = false;          ///< gap acceptance replaced the longitudinal task by Stop
  bool waiting_for_gap = false;   ///< gap acceptance kept the ego in its lane (lane change)
  bool plan_discarded = false;    ///< the stall watch discarded the plan this cycle
  double build_ms = 0.0;          ///< select + compose + parameters + initial state
  double solve_ms = 0.0;          ///< the C/GMRES update
  double residual = 0.0;          ///< ‖F‖ the solver tracks
  int gmres_iterations = 0;
  int evaluations = 0;            ///< work of the update: evaluations of every term (≤ the budget)
  int products = 0;               ///< and Jacobian products
  solver::Status status = solver::Status::kOk;
  /// kNone: ddelta, da are the plan's. Otherwise the plan was not trusted (fallback_reason says
  /// why) and they are the minimal-risk manoeuvre's (builder/minimal_risk.hpp).
  FallbackKind fallback = FallbackKind::kNone;
  std::string fallback_reason;
  double worst_violation = 0.0;   ///< [m] the plan check's largest safety row (≤ 0: inside)
  std::vector<PredictedBlock> blocks;
};

class MpcBuilder {
 public:
  explicit MpcBuilder(MpcBuilderSettings settings);
  // The Aggregator and the Composer refer to the pool, the bindings to cached problems.
  MpcBuilder(const MpcBuilder&) = delete;
  MpcBuilder& operator=(const MpcBuilder&) = delete;

  /// Register user primitive types here before the first step …
  PrimitivePool& pool() { return pool_; }
  /// … and the rules that select them.
  Aggregator& aggregator() { return aggregator_; }
  const MpcBuilderSettings& settings() const { return settings_; }

  /// The cold start, before the controller engages (a vehicle initialises its controller before
  /// it drives): composes the problem of the situation and converges C/GMRES on it by
  /// Newton-GMRES, without the per-cycle budget. Returns its report. step() does the same on its
  /// first call when engage() was not called (and its solve time then includes it).
  solver::InitializeReport engage(const Observation& observation, const TaskCommand& task);

  /// One control cycle. Throws std::invalid_argument for a malformed observation (NaN/Inf) or a
  /// task naming an agent that is not observed. A plan that fails the plan check (a failing
  /// solver, a residual too large, a predicted intrusion) is not applied: the result's input is
  /// then the minimal-risk manoeuvre's and its `fallback` says which.
  const StepResult& step(const Observation& observation, const TaskCommand& task);

  /// Stage vectors z_k = [x_k; u_k], k = 0 … N, of the last step (nz per row).
  std::span<const double> trajectory() const;
  int stage_size() const;
  const ocp::Problem* problem() const { return problem_; }
  /// Start a new drive: forget the warm start, what the rules and gap acceptance keep, and the
  /// last task (composed problems stay cached: they hold no state of a drive).
  void reset();

 private:
  using Bindings = std::vector<std::unique_ptr<PrimitiveBinding>>;
  /// Selects, composes and parameterises the problem of the situation (the builder part of a
  /// cycle) and returns it; sets x0_ and the result's build fields.
  ocp::Problem& prepare(const Observation& observation, const TaskCommand& commanded);
  /// Writes every instance's parameters and the initial state of every block.
  void write_cycle_inputs(ocp::Problem& problem, const Bindings& bindings, const Observation& obs,
                          const TaskCommand& task);

  MpcBuilderSettings settings_;
  PrimitivePool pool_;
  Aggregator aggregator_;
  GapAcceptance gap_acceptance_;
  PlanCheck plan_check_;
  MinimalRiskManoeuvre minimal_risk_;
  StallWatch stall_watch_;
  Composer composer_;
  std::map<const ocp::Problem*, Bindings> bindings_;  ///< per cached problem, one per member
  std::unique_ptr<solver::CGMRES> solver_;
  ocp::Problem* problem_ = nullptr;
  PrimitiveSet set_;
  std::vector<double> x0_;
  TaskCommand last_task_;
  /// The lane centre of the last lane-keep task: where a lane change started from.
  double origin_lane_d_ = 0.0;
  bool have_origin_lane_ = false;
  double previous_lane_d_ = 0.0;  // the lane kept before origin_lane_d_
  bool have_previous_lane_ = false;
  TaskCommand prepared_task_;  ///< the task of the last prepare(), after gap acceptance
  bool have_task_ = false;
  StepResult result_;
};

}  // namespace mpcb::builder

#include "builder/mpc_builder.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "builder/driving/driving_library.hpp"
#include "primitives/ego_state.hpp"

namespace mpcb::builder {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Equal, or both NaN (no passing side).
bool same_offset(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// The references and kinds of two task commands differ (what the continuation cannot follow).
bool task_changed(const TaskCommand& a, const TaskCommand& b) {
  return a.lateral != b.lateral || a.longitudinal != b.longitudinal || a.d_ref != b.d_ref ||
         a.v_ref != b.v_ref || a.gap != b.gap || a.s_stop != b.s_stop || a.avoid_id != b.avoid_id ||
         a.lead_id != b.lead_id || !same_offset(a.pass_d, b.pass_d);
}

}  // namespace

solver::Settings solver_settings(const MpcBuilderSettings& s) {
  solver::Settings out = s.solver;
  out.steps = s.primitives.horizon.steps;
  out.dt = s.primitives.horizon.dt;
  // The plant's rate limits, for the solver (config/default.yaml: limits.ddelta_max, jerk_max).
  if (out.input_bounds.empty()) {
    out.input_bounds.assign(primitives::input::kSize, 0.0);
    out.input_bounds[primitives::input::kDdelta] = s.primitives.limits.ddelta_max;
    out.input_bounds[primitives::input::kDa] = s.primitives.limits.jerk_max;
  }
  return out;
}

MpcBuilder::MpcBuilder(MpcBuilderSettings settings)
    : settings_(std::move(settings)),
      aggregator_(pool_),
      gap_acceptance_(settings_.gap_acceptance, settings_.primitives.vehicle.cg_to_front(),
                      settings_.primitives.vehicle.length, settings_.primitives.vehicle.width),
      plan_check_(settings_.plan_check),
      minimal_risk_(settings_.minimal_risk, settings_.primitives),
      stall_watch_(settings_.stall_watch),
      composer_(pool_, primitives::input_space(), settings_.primitives.horizon) {
  solver_settings(settings_).validate();
  if (settings_.task_change_newton_iterations < 0) {
    throw std::invalid_argument(
        "[mpcb::builder::MpcBuilderSettings] task_change_newton_iterations must be non-negative");
  }
  driving::register_types(pool_, settings_.primitives);
  driving::register_rules(aggregator_, settings_.aggregator);
}

void MpcBuilder::write_cycle_inputs(ocp::Problem& p, const Bindings& bindings,
                                    const Observation& obs, const TaskCommand& task) {
  // NaN first: a block no binding writes is an error, not a stale or zero state.
  x0_.assign(static_cast<std::size_t>(p.nx()), std::numeric_limits<double>::quiet_NaN());
  const std::span<double> params = p.parameters();
  for (std::size_t m = 0; m < bindings.size(); ++m) {
    const CycleInputs in{obs, task, set_.requests[m]};
    bindings[m]->write_parameters(in, params);
    bindings[m]->write_initial_state(in, x0_);
  }
  result_.blocks.clear();
  for (const ocp::BlockLayout& b : p.blocks()) {
    for (int i = 0; i < b.size(); ++i) {
      if (std::isnan(x0_[static_cast<std::size_t>(b.offset + i)])) {
        throw std::logic_error("[mpcb::builder] primitive '" +
                               p.members()[static_cast<std::size_t>(b.member)].name +
                               "' wrote no initial state for block '" + b.name + "'");
      }
    }
    PredictedBlock pb;
    pb.block = b.name;
    pb.offset = b.offset;
    pb.size = b.size();
    pb.track_id = set_.requests[static_cast<std::size_t>(b.member)].track_id;
    result_.blocks.push_back(pb);
  }
}

ocp::Problem& MpcBuilder::prepare(const Observation& obs, const TaskCommand& commanded) {
  validate(obs);
  if (std::isinf(commanded.pass_d)) {
    throw std::invalid_argument("[mpcb::builder] the task's pass_d must be a lateral offset or NaN (no side)");
  }
  const TaskCommand& task = gap_acceptance_.apply(obs, commanded);
  result_.yielding = gap_acceptance_.yielding();
  result_.waiting_for_gap = gap_acceptance_.waiting_for_gap();
  aggregator_.select(obs, task, set_);
  bool built = false;
  ocp::Problem& problem = composer_.compose(set_, &built);
  if (built) {
    Bindings bindings;
    for (std::size_t m = 0; m < set_.requests.size(); ++m) {
      bindings.push_back(pool_.type(set_.requests[m].type).bind(problem, static_cast<int>(m)));
    }
    bindings_[&problem] = std::move(bindings);
  }
  write_cycle_inputs(problem, bindings_.at(&problem), obs, task);
  result_.switched = problem_ != nullptr && &problem != problem_;
  result_.composed_now = built;
  if (problem_ != &problem) {
    result_.set_summary = set_.summary();
    result_.signature = set_.signature();
  }
  result_.state_dim = problem.nx();
  prepared_task_ = task;
  return problem;
}

solver::InitializeReport MpcBuilder::engage(const Observation& obs, const TaskCommand& commanded) {
  ocp::Problem& problem = prepare(obs, commanded);
  solver_ = std::make_unique<solver::CGMRES>(problem, solver_settings(settings_));
  const solver::InitializeReport report = solver_->initialize(obs.time, x0_);
  problem_ = &problem;
  last_task_ = prepared_task_;
  have_task_ = true;
  return report;
}

const StepResult& MpcBuilder::step(const Observation& obs, const TaskCommand& commanded) {
  const auto t0 = Clock::now();
  ocp::Problem& problem = prepare(obs, commanded);
  const TaskCommand task = prepared_task_;
  result_.build_ms = ms_since(t0);

  const auto t1 = Clock::now();
  if (!solver_) {
    solver_ = std::make_unique<solver::CGMRES>(problem, solver_settings(settings_));
    solver_->initialize(obs.time, x0_);
  } else if (result_.switched) {
    solver_->switch_problem(problem);
  } else if (have_task_ && task_changed(task, last_task_) &&
             settings_.task_change_newton_iterations > 0) {
    // Within the cycle's evaluation budget (what does not fit runs in the next cycles).
    solver_->schedule_newton(settings_.task_change_newton_iterations);
  }
  last_task_ = task;
  have_task_ = true;
  if (task.lateral == LateralTask::kLaneKeep) {
    if (have_origin_lane_ && std::abs(origin_lane_d_ - task.d_ref) > 0.1) {
      previous_lane_d_ = origin_lane_d_;
      have_previous_lane_ = true;
    }
    origin_lane_d_ = task.d_ref;
    have_origin_lane_ = true;
  }
  problem_ = &problem;
  result_.plan_discarded = stall_watch_.due(obs.time, obs.ego.v, task);
  if (result_.plan_discarded) solver_->discard_plan(settings_.stall_watch.newton_iterations);
  const solver::UpdateReport report = solver_->update(obs.time, x0_);
  result_.residual = report.residual;
  result_.gmres_iterations = report.gmres_iterations;
  result_.evaluations = report.evaluations;
  result_.products = report.products;
  result_.status = report.status;
  // Only a trusted plan is applied (and remembered for the fallback); the solver runs on from
  // its own solution either way, so it can come back.
  const double stage_dt = solver_->stage_dt(obs.time);
  const PlanVerdict verdict =
      plan_check_.check(problem, solver_->trajectory(), stage_dt, report.residual, report.status);
  result_.worst_violation = verdict.worst_violation;
  if (verdict.trusted) {
    minimal_risk_.trust(solver_->solution(), problem.nu(), obs.time);
    const auto u = solver_->input();
    result_.ddelta = u[primitives::input::kDdelta];
    result_.da = u[primitives::input::kDa];
    result_.fallback = FallbackKind::kNone;
    result_.fallback_reason.clear();
  } else {
    // Lanes to cruise to: the task's, then the one a lane change started from (or, keeping a
    // lane, the one kept before it: after a swerve around an obstacle, the lane it swerved from).
    const bool changing = task.lateral == LateralTask::kLaneChange;
    const double other = changing ? origin_lane_d_ : previous_lane_d_;
    const bool have_other = changing ? have_origin_lane_ : have_previous_lane_;
    const double lanes[2] = {task.d_ref, other};
    const bool two = have_other && std::abs(other - task.d_ref) > 0.1;
    const FallbackInput f = minimal_risk_.input(
        problem, plan_check_, x0_, stage_dt, obs, task,
        verdict.intrusion ? solver_->trajectory() : std::span<const double>{},
        std::span<const double>(lanes, two ? 2 : 1));
    result_.ddelta = f.ddelta;
    result_.da = f.da;
    result_.fallback = f.kind;
    result_.fallback_reason = verdict.reason;
  }
  result_.solve_ms = ms_since(t1);
  return result_;
}

std::span<const double> MpcBuilder::trajectory() const {
  return solver_ ? solver_->trajectory() : std::span<const double>{};
}

int MpcBuilder::stage_size() const { return problem_ ? problem_->nz() : 0; }

void MpcBuilder::reset() {
  solver_.reset();
  problem_ = nullptr;
  have_task_ = false;
  last_task_ = {};
  prepared_task_ = {};
  have_origin_lane_ = false;
  have_previous_lane_ = false;
  result_ = {};
  aggregator_.reset();
  gap_acceptance_.reset();
  minimal_risk_.reset();
  stall_watch_.reset();
}

}  // namespace mpcb::builder

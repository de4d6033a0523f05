#include "builder/mpc_builder.hpp"

#include <cmath>
#include <stdexcept>

#include "builder/driving_pool.hpp"

namespace mpcb::builder {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int find_parameter(const ocp::Problem& p, const std::string& name) {
  try {
    return p.parameter_index(name);
  } catch (const std::invalid_argument&) {
    return -1;
  }
}

/// The references and kinds of two task commands differ (what the continuation cannot follow).
bool task_changed(const TaskCommand& a, const TaskCommand& b) {
  return a.lateral != b.lateral || a.longitudinal != b.longitudinal || a.d_ref != b.d_ref ||
         a.v_ref != b.v_ref || a.gap != b.gap || a.s_stop != b.s_stop || a.avoid_id != b.avoid_id ||
         a.lead_id != b.lead_id;
}

void set_if(ocp::Problem& p, int index, double value) {
  if (index >= 0) p.set_parameter(index, value);
}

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

}  // namespace

MpcBuilder::MpcBuilder(MpcBuilderSettings settings)
    : settings_(std::move(settings)),
      aggregator_(settings_.aggregator),
      gap_acceptance_(settings_.gap_acceptance, settings_.primitives.vehicle.cg_to_front(),
                      settings_.primitives.vehicle.length),
      composer_(pool_, primitives::input_space(), settings_.primitives.horizon) {
  solver_settings(settings_).validate();
  if (settings_.task_change_newton_iterations < 0) {
    throw std::invalid_argument(
        "[mpcb::builder::MpcBuilderSettings] task_change_newton_iterations must be non-negative");
  }
  register_driving_primitives(pool_, settings_.primitives);
}

MpcBuilder::Handles MpcBuilder::find_handles(const ocp::Problem& p, const PrimitiveSet& set) const {
  Handles h;
  h.curvature = primitives::curvature_slots(p);
  for (const char* lateral : {primitives::kLk, primitives::kLc, primitives::kAvoid}) {
    const std::string n(lateral);
    if (h.y_min < 0) h.y_min = find_parameter(p, n + ".y_min");
    if (h.y_max < 0) h.y_max = find_parameter(p, n + ".y_max");
    if (h.y_ref < 0) h.y_ref = find_parameter(p, n + ".y_ref");
  }
  h.x_o = find_parameter(p, std::string(primitives::kAvoid) + ".x_o");
  h.y_o = find_parameter(p, std::string(primitives::kAvoid) + ".y_o");
  h.v_ref = find_parameter(p, std::string(primitives::kCs) + ".v_ref");
  h.d_acc = find_parameter(p, std::string(primitives::kAcc) + ".d_acc");
  h.lead_length = find_parameter(p, std::string(primitives::kAcc) + ".lead_length");
  h.x_stop = find_parameter(p, std::string(primitives::kStop) + ".x_stop");
  for (const SlotAssignment& s : set.slots) {
    const std::string n = s.type + "(" + std::to_string(s.slot) + ").";
    h.agents.push_back({find_parameter(p, n + "heading"), find_parameter(p, n + "length"),
                        find_parameter(p, n + "width"), find_parameter(p, n + "radius")});
  }
  return h;
}

void MpcBuilder::set_parameters(ocp::Problem& p, const Handles& h, const Observation& obs,
                                const TaskCommand& task) {
  primitives::set_curvature(p, h.curvature, obs.curvature, obs.ego.s - 50.0);
  // y_min / y_max are the road edges less road_margin: the lateral rows bound the footprint's corners
  // (primitives/lateral.cpp), which at θ = 0 keeps the centre half a width inside them.
  const double margin = settings_.primitives.limits.road_margin;
  set_if(p, h.y_min, obs.d_min + margin);
  set_if(p, h.y_max, obs.d_max - margin);
  set_if(p, h.y_ref, task.d_ref);
  set_if(p, h.v_ref, task.v_ref);
  set_if(p, h.d_acc, task.gap);
  set_if(p, h.x_stop, task.s_stop);
  if (h.x_o >= 0) {
    for (const AgentObservation& a : obs.agents) {
      if (a.id != task.avoid_id) continue;
      p.set_parameter(h.x_o, a.s);
      set_if(p, h.y_o, a.d);
    }
  }
  for (std::size_t i = 0; i < set_.slots.size(); ++i) {
    const AgentObservation& a = obs.agents[static_cast<std::size_t>(set_.slots[i].observation_index)];
    const Handles::Agent& ah = h.agents[i];
    set_if(p, ah.heading, a.heading);
    set_if(p, ah.length, a.length);
    set_if(p, ah.width, a.width);
    set_if(p, ah.radius, 0.5 * a.width);
    if (a.id == task.lead_id) set_if(p, h.lead_length, a.length);
  }
}

void MpcBuilder::set_initial_state(const ocp::Problem& p, const Observation& obs) {
  x0_.resize(static_cast<std::size_t>(p.nx()));
  const EgoObservation& e = obs.ego;
  const double ego[primitives::ego::kSize] = {e.s, e.d, e.heading, e.v, e.a, e.delta, e.vy, e.yaw_rate};
  result_.blocks.clear();
  for (const ocp::BlockLayout& b : p.blocks()) {
    PredictedBlock pb;
    pb.block = b.name;
    pb.offset = b.offset;
    pb.size = b.size();
    double* x = x0_.data() + b.offset;
    if (b.name == primitives::kEgoBlock) {
      std::copy(ego, ego + primitives::ego::kSize, x);
    } else {
      for (const SlotAssignment& s : set_.slots) {
        if (s.block != b.name) continue;
        const AgentObservation& a = obs.agents[static_cast<std::size_t>(s.observation_index)];
        if (s.type == "CV") {
          // Heading and world speed: (1 − κ d) vs is the speed along the tangent.
          namespace cv = primitives::crossing;
          const double along = (1.0 - obs.curvature.kappa_at(a.s) * a.d) * a.vs;
          x[cv::kX] = a.s;
          x[cv::kY] = a.d;
          x[cv::kHeading] = a.heading;
          x[cv::kSpeed] = std::hypot(along, a.vd);
        } else {
          x[primitives::agent::kX] = a.s;
          x[primitives::agent::kY] = a.d;
          x[primitives::agent::kVx] = a.vs;
          x[primitives::agent::kVy] = a.vd;
        }
        pb.track_id = s.track_id;
      }
    }
    result_.blocks.push_back(pb);
  }
}

ocp::Problem& MpcBuilder::prepare(const Observation& obs, const TaskCommand& commanded) {
  validate(obs);
  const TaskCommand& task = gap_acceptance_.apply(obs, commanded);
  result_.yielding = gap_acceptance_.yielding();
  result_.waiting_for_gap = gap_acceptance_.waiting_for_gap();
  aggregator_.select(obs, task, set_);
  bool built = false;
  ocp::Problem& problem = composer_.compose(set_, &built);
  if (built) {
    handles_.emplace(&problem, find_handles(problem, set_));
  }
  const Handles& h = handles_.at(&problem);
  set_parameters(problem, h, obs, task);
  set_initial_state(problem, obs);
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
  problem_ = &problem;
  const solver::UpdateReport report = solver_->update(obs.time, x0_);
  result_.solve_ms = ms_since(t1);
  result_.residual = report.residual;
  result_.gmres_iterations = report.gmres_iterations;
  result_.evaluations = report.evaluations;
  result_.products = report.products;
  result_.status = report.status;
  const auto u = solver_->input();
  result_.ddelta = u[primitives::input::kDdelta];
  result_.da = u[primitives::input::kDa];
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
  aggregator_.reset();
  gap_acceptance_.reset();
}

}  // namespace mpcb::builder

#include "builder/minimal_risk.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "builder/friction_limits.hpp"
#include "primitives/ego_state.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder {

namespace ego = primitives::ego;

const char* to_string(FallbackKind kind) {
  switch (kind) {
    case FallbackKind::kNone: return "none";
    case FallbackKind::kShiftedPlan: return "shifted_plan";
    case FallbackKind::kBrakeInLane: return "brake_in_lane";
    case FallbackKind::kCruiseToLane: return "cruise_to_lane";
    case FallbackKind::kBrakeToLane: return "brake_to_lane";
    case FallbackKind::kBrakeHard: return "brake_hard";
    case FallbackKind::kSolverPlan: return "solver_plan";
  }
  return "?";
}

void MinimalRiskSettings::validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0 && std::isfinite(v))) {
      throw std::invalid_argument(std::string("[mpcb::builder::MinimalRiskSettings] ") + name +
                                  " must be finite and > 0");
    }
  };
  if (!(hold_time >= 0.0 && std::isfinite(hold_time))) {
    throw std::invalid_argument("[mpcb::builder::MinimalRiskSettings] hold_time must be finite and >= 0 s");
  }
  positive(deceleration, "deceleration");
  positive(lane_capture, "lane_capture");
  positive(lateral_gain, "lateral_gain");
  positive(steering_time, "steering_time");
  positive(accel_time, "accel_time");
  positive(speed_gain, "speed_gain");
  positive(assumed_friction, "assumed_friction");
  if (!(grip_use > 0.0 && grip_use <= 1.0)) {
    throw std::invalid_argument("[mpcb::builder::MinimalRiskSettings] grip_use must be in (0, 1]");
  }
}

MinimalRiskManoeuvre::MinimalRiskManoeuvre(MinimalRiskSettings settings,
                                           const primitives::Config& config)
    : settings_(settings), limits_(config.limits), wheelbase_(config.vehicle.wheelbase) {
  settings_.validate();
}

void MinimalRiskManoeuvre::trust(std::span<const double> inputs, int nu, double time) {
  plan_.assign(inputs.begin(), inputs.end());
  nu_ = nu;
  trusted_time_ = time;
  have_plan_ = nu >= 2 && !plan_.empty();
  braking_ = false;
}

void MinimalRiskManoeuvre::reset() {
  plan_.clear();
  have_plan_ = false;
  braking_ = false;
}

std::pair<double, double> MinimalRiskManoeuvre::brake_in_lane(const EgoObservation& e,
                                                              const Observation& obs,
                                                              double deceleration,
                                                              double accel_time) const {
  return brake_to(e, obs, deceleration, accel_time, held_d_);
}

std::pair<double, double> MinimalRiskManoeuvre::brake_to(const EgoObservation& e, const Observation& obs,
                                                         double deceleration, double accel_time,
                                                         double d_target) const {
  // Once (nearly) stopped, a small holding deceleration keeps the ego standing without a jerk
  // into reverse (the plant does not reverse).
  return drive_to(e, obs, e.v > 0.1 ? -deceleration : -0.5, d_target, accel_time);
}

std::pair<double, double> MinimalRiskManoeuvre::drive_to(const EgoObservation& e, const Observation& obs,
                                                         double a_target, double d_target,
                                                         double accel_time) const {
  const auto [a_min, a_max] = acceleration_limits(limits_, obs);
  a_target = std::clamp(a_target, a_min, a_max);
  const double da = std::clamp((a_target - e.a) / accel_time, -limits_.jerk_max, limits_.jerk_max);
  // Lateral: feed-forward of the line's curvature plus a Stanley term on the heading relative to
  // the line and the lateral error (slow speeds floored at 1 m/s).
  const double error = e.d - d_target;
  double delta_target = std::atan(wheelbase_ * obs.curvature.kappa_at(e.s)) - e.heading -
                        std::atan(settings_.lateral_gain * error / std::max(e.v, 1.0));
  // Within the friction circle: what the acceleration target leaves for cornering (at least a
  // third of the grip, so that braking hard still steers), a share of it used.
  const double grip = road_grip(obs, settings_.assumed_friction);
  const double lateral =
      settings_.grip_use * std::max(std::sqrt(std::max(grip * grip - a_target * a_target, 0.0)), grip / 3.0);
  const double v2 = std::max(e.v * e.v, 1.0);
  const double delta_grip = std::atan(wheelbase_ * lateral / v2);
  delta_target = std::clamp(delta_target, std::max(limits_.delta_min, -delta_grip),
                            std::min(limits_.delta_max, delta_grip));
  const double ddelta = std::clamp((delta_target - e.delta) / settings_.steering_time,
                                   -limits_.ddelta_max, limits_.ddelta_max);
  return {ddelta, da};
}

template <class Policy>
void MinimalRiskManoeuvre::roll_out(const ocp::Problem& problem, std::span<const double> x0,
                                    double stage_dt, Policy&& policy, std::vector<double>& z) {
  const int nx = problem.nx(), nz = problem.nz(), steps = problem.horizon().steps;
  z.assign(static_cast<std::size_t>((steps + 1) * nz), 0.0);
  f_.resize(static_cast<std::size_t>(nx));
  std::copy(x0.begin(), x0.begin() + nx, z.begin());
  for (int k = 0; k <= steps; ++k) {
    double* zk = z.data() + static_cast<std::ptrdiff_t>(k) * nz;
    policy(k, zk, zk + nx);
    if (k == steps) break;
    problem.dynamics(zk, f_.data());
    double* next = zk + nz;
    for (int i = 0; i < nx; ++i) next[i] = zk[i] + stage_dt * f_[static_cast<std::size_t>(i)];
  }
}

namespace {

/// How hard the ego meets what safety row `row` keeps it from at stage k of `z`. Against a vehicle
/// (a PV or CV row) behind the ego there, the relative speed of the two, from their predicted
/// positions at stages k and k + 1: slowing down in front of a faster follower only makes it hit
/// harder. Against anything else — a vehicle ahead, alongside or crossing, a pedestrian, an
/// obstacle, the road edge — the ego's own speed: there the ego is the one that strikes, and the
/// speed it has shed is what it controls (a standing ego is the least harm a pedestrian can come
/// to; a crossing car's own speed would swamp the relative one).
/// `ix`: the index of the ego's x in z.
double closing_speed(const ocp::Problem& problem, std::span<const double> z, double stage_dt, int ix, int k,
                     int row) {
  const int nz = problem.nz();
  const int rows = static_cast<int>(z.size()) / nz;
  const int k0 = std::min(k, rows - 2), k1 = k0 + 1;
  const auto velocity = [&](int offset) {
    const double* a = z.data() + static_cast<std::ptrdiff_t>(k0) * nz + offset;
    const double* b = z.data() + static_cast<std::ptrdiff_t>(k1) * nz + offset;
    return std::pair{(b[0] - a[0]) / stage_dt, (b[1] - a[1]) / stage_dt};
  };
  const auto [vx, vy] = velocity(ix);
  // The member whose rows hold `row` (their ranges are disjoint), if it is a vehicle's.
  const auto members = problem.members();
  const auto owner = std::find_if(members.begin(), members.end(), [&](const ocp::MemberLayout& l) {
    return row >= l.inequality_offset && row < l.inequality_offset + l.num_inequalities;
  });
  const auto kind = [&](const char* prefix) { return owner->name.rfind(std::string(prefix) + "(", 0) == 0; };
  if (owner == members.end() || !(kind(primitives::kPv) || kind(primitives::kCv))) return std::hypot(vx, vy);
  const int member = static_cast<int>(owner - members.begin());
  for (const ocp::BlockLayout& b : problem.blocks()) {
    if (b.member != member || b.controlled || b.size() < 2) continue;
    const double* zk = z.data() + static_cast<std::ptrdiff_t>(k0) * nz;
    if (zk[b.offset] >= zk[ix]) break;  // ahead, alongside or crossing: the ego's speed
    const auto [ax, ay] = velocity(b.offset);
    return std::hypot(vx - ax, vy - ay);
  }
  return std::hypot(vx, vy);
}

}  // namespace

FallbackInput MinimalRiskManoeuvre::input(const ocp::Problem& problem, PlanCheck& check,
                                          std::span<const double> x0, double stage_dt,
                                          const Observation& obs, const TaskCommand& task,
                                          std::span<const double> solver_plan,
                                          std::span<const double> lane_centres) {
  // The lane braking holds is chosen when braking begins: a shifted plan or a cruise applied
  // before it may have carried the ego across a lane line since the fallback engaged.
  if (!braking_) {
    held_d_ = std::abs(obs.ego.d - task.d_ref) <= settings_.lane_capture ? task.d_ref : obs.ego.d;
  }
  const double whole = problem.horizon().steps * stage_dt;
  const int iu = problem.nx();  // u_k follows x_k in z_k; δ̇ then ȧ (primitives/ego_state.hpp)
  const int is = problem.index_of(ego::var(ego::kX)), id = problem.index_of(ego::var(ego::kY)),
            ih = problem.index_of(ego::var(ego::kTheta)), iv = problem.index_of(ego::var(ego::kV)),
            ia = problem.index_of(ego::var(ego::kA)), idelta = problem.index_of(ego::var(ego::kDelta));
  struct Candidate {
    FallbackKind kind;
    double ddelta, da;
    bool keeps_clear;  ///< no further intrusion over the whole horizon
    double worst;   ///< largest safety row over the horizon
    double impact;  ///< the closing speed where it first intrudes further (0: it does not)
  };
  std::vector<Candidate> candidates;
  candidates.reserve(6 + lane_centres.size());

  const auto candidate = [&](FallbackKind kind, std::span<const double> z) {
    const PlanCheck::Scan scanned = check.scan(problem, z, stage_dt, whole);
    const int k = scanned.first.stage;
    return Candidate{kind, z[static_cast<std::size_t>(iu)], z[static_cast<std::size_t>(iu + 1)],
                     k < 0, scanned.worst,
                     k < 0 ? 0.0 : closing_speed(problem, z, stage_dt, is, k, scanned.first.row)};
  };
  const double age = obs.time - trusted_time_;
  if (have_plan_ && age <= settings_.hold_time + 1e-9) {
    const int stages = static_cast<int>(plan_.size()) / nu_;
    const int shift = std::max(0, static_cast<int>(std::lround(age / stage_dt)));
    roll_out(problem, x0, stage_dt, [&](int k, const double*, double* u) {
      const int j = std::min(shift + k, stages - 1);
      for (int i = 0; i < nu_; ++i) u[i] = plan_[static_cast<std::size_t>(j * nu_ + i)];
    }, shifted_z_);
    candidates.push_back(candidate(FallbackKind::kShiftedPlan, shifted_z_));
  }
  const auto ego_at = [&](const double* x) {
    EgoObservation e;
    e.s = x[is];
    e.d = x[id];
    e.heading = x[ih];
    e.v = x[iv];
    e.a = x[ia];
    e.delta = x[idelta];
    return e;
  };
  // Braking towards `deceleration` with time constant `accel_time`, steering to offset `d`.
  const auto brake = [&](double deceleration, double accel_time, double d) {
    return [&, deceleration, accel_time, d](int, const double* x, double* u) {
      const auto [ddelta, da] = brake_to(ego_at(x), obs, deceleration, accel_time, d);
      u[0] = ddelta;
      u[1] = da;
    };
  };
  roll_out(problem, x0, stage_dt, brake(settings_.deceleration, settings_.accel_time, held_d_), brake_z_);
  candidates.push_back(candidate(FallbackKind::kBrakeInLane, brake_z_));
  if (task.longitudinal != LongitudinalTask::kStop) {
    cruise_z_.resize(std::max(cruise_z_.size(), lane_centres.size()));
    for (std::size_t c = 0; c < lane_centres.size(); ++c) {
      const double d_target = lane_centres[c];
      roll_out(problem, x0, stage_dt, [&](int, const double* x, double* u) {
        const EgoObservation e = ego_at(x);
        const double a_target = std::max(settings_.speed_gain * (task.v_ref - e.v), -settings_.deceleration);
        const auto [ddelta, da] = drive_to(e, obs, a_target, d_target, settings_.accel_time);
        u[0] = ddelta;
        u[1] = da;
      }, cruise_z_[c]);
      candidates.push_back(candidate(FallbackKind::kCruiseToLane, cruise_z_[c]));
    }
  }
  // Braking into the task's lane, when braking in lane holds another.
  if (std::abs(task.d_ref - held_d_) > 0.1) {
    roll_out(problem, x0, stage_dt, brake(settings_.deceleration, settings_.accel_time, task.d_ref), brake_task_z_);
    candidates.push_back(candidate(FallbackKind::kBrakeToLane, brake_task_z_));
  }
  // Hard: to a_min at the jerk limit (a time constant far below any ramp the limit allows).
  roll_out(problem, x0, stage_dt, brake(-acceleration_limits(limits_, obs).first, 0.02, held_d_), hard_z_);
  candidates.push_back(candidate(FallbackKind::kBrakeHard, hard_z_));

  const auto chosen = [&](const Candidate& c) {
    braking_ = c.kind == FallbackKind::kBrakeInLane || c.kind == FallbackKind::kBrakeHard ||
               c.kind == FallbackKind::kBrakeToLane;
    if (c.kind == FallbackKind::kBrakeToLane) held_d_ = task.d_ref;
    return FallbackInput{c.kind, c.ddelta, c.da, c.worst};
  };
  for (const Candidate& c : candidates) {
    if (c.keeps_clear) return chosen(c);
  }
  // Least-bad below: cruising is chosen only when it keeps clear (it does not aim at a low
  // impact speed).
  std::erase_if(candidates, [](const Candidate& c) { return c.kind == FallbackKind::kCruiseToLane; });
  if (!solver_plan.empty()) {
    candidates.push_back(candidate(FallbackKind::kSolverPlan, solver_plan));
  }
  // The shifted plan is there for continuity, not as a way into a collision: not among these.
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.kind == FallbackKind::kShiftedPlan) continue;
    const bool tie = best && std::abs(c.impact - best->impact) <= 0.05;
    if (!best || (tie ? c.da < best->da : c.impact < best->impact)) best = &c;
  }
  return chosen(*best);
}

}  // namespace mpcb::builder

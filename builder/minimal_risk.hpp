#pragma once
/// What the builder applies while no plan is trusted (builder/plan_check.hpp): the minimal-risk
/// manoeuvre (docs/builder.md, "Trusting a plan"). Candidates, each rolled out over the horizon
/// through the current problem's own model (the ego's dynamics and its prediction of every agent)
/// and judged by the plan check's safety rows over the whole horizon:
///
///  1. the last trusted plan's inputs, shifted by the time elapsed, for up to `hold_time` after
///     it was solved (U = {δ̇, ȧ} is the same in every problem, so a problem switch does not void
///     it): a short glitch does not interrupt a manoeuvre that was safe a moment ago;
///  2. brake in lane: ȧ drives a towards −`deceleration` (a small holding deceleration once
///     stopped); δ̇ drives δ towards a Stanley steering angle that holds the lane the ego is in
///     (the task's lane centre when within `lane_capture` of it, otherwise the lateral offset it
///     had when braking began: a shifted plan or a cruise may have moved it since the fallback
///     engaged). Both within the plant's input limits;
///  3. cruise to a lane centre, for each lane centre given (the task's target lane, then the lane
///     a lane change started from), unless the task is to stop: a drives towards the task's speed
///     (P gain `speed_gain`, within −`deceleration` and limits.a_max), δ towards the Stanley angle
///     of that centre. Braking is not always the least risk: half-way through a lane change, with
///     a faster car closing in from behind in the target lane, braking is what makes it hit;
///  4. brake into the task's lane, when braking in lane (2.) holds another offset (the ego more
///     than `lane_capture` off the task's lane centre when braking began): braking as in 2.
///     while δ drives towards the Stanley angle of the task's lane centre. Half-way out of its
///     lane, the ego braking where it is straddles the lane beside, where a car closing from
///     behind does not stop. Once chosen, braking in lane holds the task's lane;
///  5. brake hard in lane: the same as 2. towards the vehicle's a_min (limits.a_min, cut to −μ̂ g
///     on a road of known friction: builder/friction_limits.hpp), at the jerk limit;
///  6. the solver's own plan, when it converged and was refused only for a predicted intrusion.
///
/// The first of 1–5 whose rollout does not intrude further (PlanCheck::scan) over
/// the whole horizon is applied; when none does, the candidate among 2, 4, 5, 6 whose ego is slowest where it first intrudes
/// further (beyond the limit and 5 cm beyond where it already is; 0 when it does not), ties
/// (within 0.05 m/s) going to the harder braking: where a collision can no longer be ruled out, the
/// least impact speed. (A converged plan under the relaxed barrier may speed up to get *through* an
/// unavoidable intrusion sooner; this rule never prefers it for that.)

#include <span>
#include <vector>

#include "builder/observation.hpp"
#include "builder/plan_check.hpp"
#include "builder/task_command.hpp"
#include "ocp/problem.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder {

struct MinimalRiskSettings {
  double hold_time = 1.0;       ///< [s] the last trusted plan is a candidate this long
  double deceleration = 4.0;    ///< [m/s²] braking target (within the vehicle's a_min)
  double lane_capture = 1.0;    ///< [m] within this of the task's lane centre the ego holds it
  double lateral_gain = 1.0;    ///< [1/s] lateral error to steering (Stanley gain)
  double steering_time = 0.2;   ///< [s] time constant of δ towards its target
  double accel_time = 0.3;      ///< [s] time constant of a towards its target
  double speed_gain = 0.5;      ///< [1/s] cruising: speed error to acceleration target
  /// The steering target is cut so that the lateral acceleration v² tan δ / L stays within this
  /// share of what the friction circle leaves beside the acceleration target: a Stanley law at
  /// highway speed asks for more than the tyres give, and a braking vehicle that oversteers spins.
  double grip_use = 0.8;
  double assumed_friction = 1.0;  ///< μ for that cut when the observation carries no μ̂
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

enum class FallbackKind {
  kNone, kShiftedPlan, kBrakeInLane, kCruiseToLane, kBrakeToLane, kBrakeHard, kSolverPlan
};
const char* to_string(FallbackKind kind);

struct FallbackInput {
  FallbackKind kind = FallbackKind::kNone;
  double ddelta = 0.0, da = 0.0;
  double worst_violation = 0.0;  ///< [m] the chosen candidate's largest safety row over the horizon
};

class MinimalRiskManoeuvre {
 public:
  MinimalRiskManoeuvre(MinimalRiskSettings settings, const primitives::Config& config);

  /// A trusted plan: its inputs per stage (nu per stage, stage 0 first, δ̇ and ȧ first) and the
  /// time it was solved at.
  void trust(std::span<const double> inputs, int nu, double time);

  /// The input to apply now, no plan being trusted. `x0`: the problem's initial state this
  /// cycle; `solver_plan`: the solver's trajectory when it is a candidate (5.), else empty;
  /// `lane_centres`: lateral offsets of the lane centres to cruise to (3.), in order of preference.
  FallbackInput input(const ocp::Problem& problem, PlanCheck& check, std::span<const double> x0,
                      double stage_dt, const Observation& observation, const TaskCommand& task,
                      std::span<const double> solver_plan, std::span<const double> lane_centres = {});

  /// Brake in lane for an ego state, towards a deceleration of `deceleration` [m/s², > 0]
  /// (bounded by limits.a_min) with time constant `accel_time` [s]: (δ̇, ȧ).
  std::pair<double, double> brake_in_lane(const EgoObservation& ego, const Observation& observation,
                                          double deceleration, double accel_time) const;
  /// Towards the acceleration `a_target` [m/s²] (time constant `accel_time`) and the Stanley
  /// steering angle of the lateral offset `d_target`: (δ̇, ȧ) within the input limits.
  std::pair<double, double> drive_to(const EgoObservation& ego, const Observation& observation,
                                     double a_target, double d_target, double accel_time) const;

  /// A new drive: no trusted plan.
  void reset();

 private:
  /// Braking as brake_in_lane, steering towards the lateral offset `d_target`.
  std::pair<double, double> brake_to(const EgoObservation& ego, const Observation& observation,
                                     double deceleration, double accel_time, double d_target) const;
  /// z_k = [x_k; u_k], k = 0 … N, from x0 with u_k = policy(k, x_k), x_{k+1} = x_k + Δτ f(z_k).
  template <class Policy>
  void roll_out(const ocp::Problem& problem, std::span<const double> x0, double stage_dt,
                Policy&& policy, std::vector<double>& z);

  MinimalRiskSettings settings_;
  primitives::LimitsConfig limits_;
  double wheelbase_;
  std::vector<double> plan_;  ///< inputs of the last trusted plan
  int nu_ = 0;
  double trusted_time_ = 0.0;
  bool have_plan_ = false;
  bool braking_ = false;  ///< the last input was a braking candidate (2., 4. or 5.), no trusted plan since
  double held_d_ = 0.0;   ///< the lateral offset braking in lane holds, chosen when braking began
  std::vector<double> shifted_z_, brake_z_, brake_task_z_, hard_z_, f_;
  std::vector<std::vector<double>> cruise_z_;  ///< one rollout per lane centre
};

}  // namespace mpcb::builder

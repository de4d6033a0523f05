#include "builder/config.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace mpcb::builder {

using config_io::Fields;
using config_io::Rule;

namespace {
constexpr std::array<std::string_view, 2> kCurvatures = {"exact", "gauss-newton"};
constexpr std::array<std::string_view, 2> kStateDerivatives = {"linearized", "difference"};
constexpr int kMaxIterations = 1000000;
}  // namespace

void describe(Fields& f, solver::Settings& s) {
  f.section("solver", [&](Fields& c) {
    c.real("horizon_growth", s.horizon_growth, Rule::kNonNegative);
    c.real("zeta", s.zeta, Rule::kPositive);
    c.real("sampling_period", s.sampling_period, Rule::kPositive);
    c.integer("kmax", s.kmax, 1, kMaxIterations);
    int derivative = s.state_derivative == solver::Settings::StateDerivative::kLinearized ? 0 : 1;
    c.choice("state_derivative", derivative, kStateDerivatives);
    s.state_derivative = derivative == 0 ? solver::Settings::StateDerivative::kLinearized
                                         : solver::Settings::StateDerivative::kDifference;
    c.real("difference_step", s.difference_step, Rule::kPositive);
    c.check(s.difference_step < 1e-2, "difference_step", "must be small (below 1e-2)");
    int curvature = s.constraint_curvature == ocp::ConstraintCurvature::kExact ? 0 : 1;
    c.choice("constraint_curvature", curvature, kCurvatures);
    s.constraint_curvature = curvature == 0 ? ocp::ConstraintCurvature::kExact : ocp::ConstraintCurvature::kGaussNewton;
    c.real("barrier_weight", s.barrier_weight, Rule::kPositive);
    c.real("barrier_relaxation", s.barrier_relaxation, Rule::kPositive);
    c.real("newton_tolerance", s.newton_tolerance, Rule::kPositive);
    c.integer("newton_max_iterations", s.newton_max_iterations, 0, kMaxIterations);
    c.integer("newton_kmax", s.newton_kmax, 1, kMaxIterations);
    c.real("newton_forcing", s.newton_forcing, Rule::kPositive);
    c.check(s.newton_forcing < 1.0, "newton_forcing", "must be in (0, 1)");
    c.integer("switch_newton_iterations", s.switch_newton_iterations, 0, kMaxIterations);
    c.real("newton_settled_residual", s.newton_settled_residual, Rule::kNonNegative);
    c.real("recovery_residual", s.recovery_residual, Rule::kNonNegative);
    c.integer("recovery_newton_iterations", s.recovery_newton_iterations, 0, kMaxIterations);
    c.real("restart_residual", s.restart_residual, Rule::kNonNegative);
    c.integer("restart_newton_iterations", s.restart_newton_iterations, 0, kMaxIterations);
    c.real("correction_residual", s.correction_residual, Rule::kNonNegative);
    c.integer("evaluation_budget", s.evaluation_budget, 0, kMaxIterations);
    c.check(s.evaluation_budget != 1, "evaluation_budget",
            "must be 0 (unbounded) or at least 2, the evaluations of one continuation step");
    c.integer("threads", s.threads, 1, 2);
    c.real("failure_residual", s.failure_residual, Rule::kPositive);
  });
}

void describe(Fields& f, AggregatorSettings& s) {
  f.section("aggregator", [&](Fields& c) {
    c.real("kbm_max_speed", s.kbm_max_speed, Rule::kNonNegative);
    c.real("hysteresis", s.hysteresis, Rule::kNonNegative);
    c.check(s.hysteresis <= s.kbm_max_speed, "hysteresis", "must be at most kbm_max_speed");
    c.real("consider_distance", s.consider_distance, Rule::kPositive);
    c.integer("max_parallel", s.max_parallel, 0, 1000);
    c.integer("max_crossing", s.max_crossing, 0, 1000);
    c.integer("max_pedestrians", s.max_pedestrians, 0, 1000);
    c.real("crossing_heading", s.crossing_heading, Rule::kPositive);
    c.check(s.crossing_heading < std::numbers::pi / 2, "crossing_heading", "must be below π/2");
    c.real("lc_merged_offset", s.lc_merged_offset, Rule::kNonNegative);
  });
}

void describe(Fields& f, GapAcceptanceSettings& s) {
  f.section("gap_acceptance", [&](Fields& g) {
    g.boolean("enabled", s.enabled);
    g.real("release_extra", s.release_extra, Rule::kNonNegative);
    g.section("zones", [&](Fields& c) {
      ZoneGapSettings& z = s.zones;
      c.boolean("enabled", z.enabled);
      c.real("go_acceleration", z.go_acceleration, Rule::kPositive);
      c.real("time_before", z.time_before, Rule::kNonNegative);
      c.real("time_after", z.time_after, Rule::kNonNegative);
      c.real("max_deceleration", z.max_deceleration, Rule::kPositive);
      c.real("stop_margin", z.stop_margin, Rule::kNonNegative);
      c.real("join_gap", z.join_gap, Rule::kNonNegative);
      c.boolean("crossing_pedestrians", z.crossing_pedestrians);
      c.real("crossing_speed", z.crossing_speed, Rule::kPositive);
      c.real("crossing_margin", z.crossing_margin, Rule::kNonNegative);
      c.real("crossing_horizon", z.crossing_horizon, Rule::kPositive);
      c.boolean("keep_clear", z.keep_clear);
      c.real("keep_clear_reach", z.keep_clear_reach, Rule::kNonNegative);
      c.boolean("paused_crossers", z.paused_crossers);
    });
    g.section("lane_change", [&](Fields& c) {
      LaneChangeGapSettings& l = s.lane_change;
      c.boolean("enabled", l.enabled);
      c.real("merge_time", l.merge_time, Rule::kPositive);
      c.real("merge_acceleration", l.merge_acceleration, Rule::kNonNegative);
      c.real("min_gap", l.min_gap, Rule::kNonNegative);
      c.real("time_gap_ahead", l.time_gap_ahead, Rule::kNonNegative);
      c.real("time_gap_behind", l.time_gap_behind, Rule::kNonNegative);
      c.real("lane_half_width", l.lane_half_width, Rule::kPositive);
      c.real("follow_gap", l.follow_gap, Rule::kPositive);
      c.real("started_offset", l.started_offset, Rule::kNonNegative);
      c.real("squeeze_time", l.squeeze_time, Rule::kNonNegative);
      c.real("drop_speed", l.drop_speed, Rule::kNonNegative);
      c.real("urgent_time", l.urgent_time, Rule::kNonNegative);
      c.real("urgent_acceleration", l.urgent_acceleration, Rule::kNonNegative);
      c.real("urgent_time_gap_scale", l.urgent_time_gap_scale, Rule::kNonNegative);
      c.real("merge_deceleration", l.merge_deceleration, Rule::kNonNegative);
    });
    g.section("avoid", [&](Fields& c) {
      AvoidPassSettings& a = s.avoid;
      c.boolean("enabled", a.enabled);
      c.real("lane_width", a.lane_width, Rule::kPositive);
      c.real("standing_speed", a.standing_speed, Rule::kPositive);
      c.real("trap_time", a.trap_time, Rule::kNonNegative);
    });
    g.section("follow", [&](Fields& c) {
      FollowSettings& l = s.follow;
      c.boolean("enabled", l.enabled);
      c.real("gap", l.gap, Rule::kPositive);
      c.real("look_ahead_time", l.look_ahead_time, Rule::kNonNegative);
    });
  });
}

void describe(Fields& f, MpcBuilderSettings& s) {
  primitives::describe(f, s.primitives);
  describe(f, s.solver);
  describe(f, s.aggregator);
  describe(f, s.gap_acceptance);
  f.section("builder", [&](Fields& c) {
    c.integer("task_change_newton_iterations", s.task_change_newton_iterations, 0, kMaxIterations);
    c.section("plan_check", [&](Fields& p) {
      PlanCheckSettings& v = s.plan_check;
      p.boolean("enabled", v.enabled);
      p.real("max_residual", v.max_residual, Rule::kPositive);
      p.real("horizon", v.horizon, Rule::kNonNegative);
      p.integer("stage_stride", v.stage_stride, 1, 100000);
      p.real("max_violation", v.max_violation, Rule::kNonNegative);
      p.real("max_bounds_violation", v.max_bounds_violation, Rule::kNonNegative);
    });
    c.section("minimal_risk", [&](Fields& m) {
      MinimalRiskSettings& v = s.minimal_risk;
      m.real("hold_time", v.hold_time, Rule::kNonNegative);
      m.real("deceleration", v.deceleration, Rule::kPositive);
      m.real("lane_capture", v.lane_capture, Rule::kPositive);
      m.real("lateral_gain", v.lateral_gain, Rule::kPositive);
      m.real("steering_time", v.steering_time, Rule::kPositive);
      m.real("accel_time", v.accel_time, Rule::kPositive);
      m.real("speed_gain", v.speed_gain, Rule::kPositive);
      m.real("grip_use", v.grip_use, Rule::kPositive);
      m.real("assumed_friction", v.assumed_friction, Rule::kPositive);
    });
    c.section("stall_watch", [&](Fields& w) {
      StallWatchSettings& v = s.stall_watch;
      w.boolean("enabled", v.enabled);
      w.real("speed", v.speed, Rule::kPositive);
      w.real("time", v.time, Rule::kPositive);
      w.integer("newton_iterations", v.newton_iterations, 1, kMaxIterations);
    });
  });
}

}  // namespace mpcb::builder

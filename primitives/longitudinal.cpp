// Longitudinal task primitives: CS, ACC, Stop (Table I, "Longitudinal Task").
#include "primitives/detail/math.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

namespace {

using namespace detail;  // NOLINT: the smooth math of the terms

constexpr double kGravity = 9.81;      // [m/s²]
constexpr double kStandingSpeed = 2.0;  // [m/s] v₀ of the friction circle's steering bound

struct AccelerationBounds {
  int a_min, a_max, grip;
};

/// g = [a_min − a, a − a_max], shared by the three; and the friction circle (a_lat² + a² ≤
/// a_grip², a_lat = v² tan δ / L the steady-turn lateral acceleration, a_grip = grip_use μ̂ g
/// written by the builder every cycle, μ̂ = 1 by default) as a bound on the steering:
///   g = ±tan δ − L √(a_grip² − a²) / (v² + v₀²)
/// (a_grip² − a² floored smoothly at (0.3 a_grip)²: braking at the limit still steers; v₀ = 2 m/s
/// keeps the bound finite standing). In radians like the δ bounds: written in m/s², the row
/// changed by v²/L per radian (100 m/s² at 16 m/s) and the relaxed barrier, whose quadratic
/// branch starts 0.01 units inside the bound, held the lane changes' switch Newton steps at
/// ‖F‖ ≈ 10⁴.
AccelerationBounds add_acceleration_bounds(ocp::Primitive& p, const Config& c) {
  const AccelerationBounds b{p.add_parameter("a_min", c.limits.a_min),
                             p.add_parameter("a_max", c.limits.a_max),
                             p.add_parameter("grip", c.limits.grip_use * kGravity)};
  p.add_inequality("accel_bounds", ocp::make_function<1, 2>([=](const auto* a, const double* q, auto* y) {
                     y[0] = q[b.a_min] - a[0];
                     y[1] = a[0] - q[b.a_max];
                   }),
                   {ego::var(ego::kA)});
  const double wheelbase = c.vehicle.wheelbase;
  p.add_inequality("friction_circle", ocp::make_function<3, 2>([=](const auto* a, const double* q, auto* y) {
                     const double grip2 = square(q[b.grip]);
                     const auto room = smooth_floor(grip2 - square(a[1]), 0.09 * grip2, 0.05 * grip2);
                     const auto bound = wheelbase * sqrt(room) / (square(a[0]) + square(kStandingSpeed));
                     const auto t = tan(a[2]);
                     y[0] = t - bound;
                     y[1] = -t - bound;
                   }),
                   {ego::var(ego::kV), ego::var(ego::kA), ego::var(ego::kDelta)});
  return b;
}

int add_terminal_weight(ocp::Primitive& p, const Config& c) {
  return p.add_parameter("terminal_weight", c.cost.terminal_scale * c.horizon.dt);
}

}  // namespace

ocp::Primitive make_cs(const Config& config, double v_ref) {
  ocp::Primitive p(kCs, kLongitudinalGroup);
  const int ivref = p.add_parameter("v_ref", v_ref);
  add_acceleration_bounds(p, config);
  const int iqv = p.add_parameter("q_v", config.cs.q_v);
  const int iqa = p.add_parameter("q_a", config.cs.q_a);
  const int iqj = p.add_parameter("q_jerk", config.cs.q_jerk);
  const int iterm = add_terminal_weight(p, config);
  // J = {‖v − v_ref‖² + ‖a‖² + ‖ȧ‖²}_Q_cs;  a = v, a [, da]
  const auto state_part = [=](const auto* a, const double* q) {
    return q[iqv] * square(a[0] - q[ivref]) + q[iqa] * square(a[1]);
  };
  p.add_stage_cost("J", ocp::make_function<3, 1>([=](const auto* a, const double* q, auto* y) {
                     y[0] = state_part(a, q) + q[iqj] * square(a[2]);
                   }),
                   {ego::var(ego::kV), ego::var(ego::kA), input::var(input::kDa)});
  p.add_terminal_cost("J_N", ocp::make_function<2, 1>([=](const auto* a, const double* q, auto* y) {
                        y[0] = q[iterm] * state_part(a, q);
                      }),
                      {ego::var(ego::kV), ego::var(ego::kA)});
  return p;
}

ocp::Primitive make_acc(const Config& config, int lead_id, double d_acc) {
  ocp::Primitive p(kAcc, kLongitudinalGroup);
  const std::string lead = agent::block(kPvBlock, lead_id);
  const int idacc = p.add_parameter("d_acc", d_acc < 0.0 ? config.acc.d_acc : d_acc);
  const int isafe = p.add_parameter("d_safe", config.acc.d_safe);
  const int ilen = p.add_parameter("lead_length", config.acc.lead_length);
  add_acceleration_bounds(p, config);
  const int iqg = p.add_parameter("q_gap", config.acc.q_gap);
  const int iqa = p.add_parameter("q_a", config.acc.q_a);
  const int iqj = p.add_parameter("q_jerk", config.acc.q_jerk);
  const int iterm = add_terminal_weight(p, config);
  const double front = config.vehicle.cg_to_front();
  // The lead is ahead: the bumper gap is x_pv − x − (CG to front bumper) − lead_length / 2.
  // J = {‖gap − d_acc‖² + ‖a‖² + ‖ȧ‖²}_Q_acc, g = [a bounds, d_safe^acc − gap].
  // a = x, x_pv, a [, da]
  const auto gap = [=](const auto* a, const double* q) {
    return a[1] - a[0] - (front + 0.5 * q[ilen]);
  };
  const auto state_part = [=](const auto* a, const double* q) {
    return q[iqg] * square(gap(a, q) - q[idacc]) + q[iqa] * square(a[2]);
  };
  p.add_stage_cost("J", ocp::make_function<4, 1>([=](const auto* a, const double* q, auto* y) {
                     y[0] = state_part(a, q) + q[iqj] * square(a[3]);
                   }),
                   {ego::var(ego::kX), lead + ".x", ego::var(ego::kA), input::var(input::kDa)});
  p.add_terminal_cost("J_N", ocp::make_function<3, 1>([=](const auto* a, const double* q, auto* y) {
                        y[0] = q[iterm] * state_part(a, q);
                      }),
                      {ego::var(ego::kX), lead + ".x", ego::var(ego::kA)});
  p.add_inequality("lead_distance", ocp::make_function<2, 1>([=](const auto* a, const double* q, auto* y) {
                     y[0] = q[isafe] - gap(a, q);
                   }),
                   {ego::var(ego::kX), lead + ".x"});
  return p;
}

ocp::Primitive make_stop(const Config& config, double x_stop) {
  ocp::Primitive p(kStop, kLongitudinalGroup);
  const int ixstop = p.add_parameter("x_stop", x_stop);
  const int itarget = p.add_parameter("target_gap", config.stop.target_gap);
  const int isafe = p.add_parameter("d_safe", config.stop.d_safe);
  add_acceleration_bounds(p, config);
  const int iqx = p.add_parameter("q_x", config.stop.q_x);
  const int iqv = p.add_parameter("q_v", config.stop.q_v);
  const int iqa = p.add_parameter("q_a", config.stop.q_a);
  const int iqj = p.add_parameter("q_jerk", config.stop.q_jerk);
  const int iterm = add_terminal_weight(p, config);
  const double front = config.vehicle.cg_to_front();
  // Front bumper x_f = x + (CG to front bumper).
  // J = {‖x_f − (x_stop − target_gap)‖² + ‖v‖² + ‖a‖² + ‖ȧ‖²}_Q_stop
  // g = [a bounds, x_f − (x_stop − d_safe^stop)]: do not pass the line (Table I's
  //     d_safe − ‖x − x_stop‖ would forbid standing near it; see docs/primitives.md).
  // a = x, v, a [, da]
  const auto state_part = [=](const auto* a, const double* q) {
    return q[iqx] * square(a[0] + front - (q[ixstop] - q[itarget])) + q[iqv] * square(a[1]) +
           q[iqa] * square(a[2]);
  };
  p.add_stage_cost("J", ocp::make_function<4, 1>([=](const auto* a, const double* q, auto* y) {
                     y[0] = state_part(a, q) + q[iqj] * square(a[3]);
                   }),
                   {ego::var(ego::kX), ego::var(ego::kV), ego::var(ego::kA), input::var(input::kDa)});
  p.add_terminal_cost("J_N", ocp::make_function<3, 1>([=](const auto* a, const double* q, auto* y) {
                        y[0] = q[iterm] * state_part(a, q);
                      }),
                      {ego::var(ego::kX), ego::var(ego::kV), ego::var(ego::kA)});
  p.add_inequality("stop_line", ocp::make_function<1, 1>([=](const auto* a, const double* q, auto* y) {
                     y[0] = a[0] + front - (q[ixstop] - q[isafe]);
                   }),
                   {ego::var(ego::kX)});
  return p;
}

}  // namespace mpcb::primitives

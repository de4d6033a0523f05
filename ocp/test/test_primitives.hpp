#pragma once
/// Test primitives of driving shape that know nothing of driving: an 8-state vehicle-like block,
/// a tracking and a speed term, agents with constant velocity and a distance constraint, and a
/// user primitive with an equality. Shared by the ocp tests and the ocp benchmark.

#include <string>

#include "ocp/problem.hpp"

namespace mpcb::ocp::testing {

inline InputSpace two_inputs() { return InputSpace{{"steer_rate", "jerk"}}; }

/// Block "car" = [px, py, th, v, a, delta, w, s]; inputs steer_rate, jerk.
inline Primitive vehicle(const std::string& name = "vehicle") {
  Primitive p(name, "ego dynamics");
  const int wheelbase = p.add_parameter("wheelbase", 2.7);
  const int lag = p.add_parameter("yaw_lag", 0.2);
  auto f = make_function<10, 8>([wheelbase, lag](const auto* a, const double* q, auto* y) {
    // a = px py th v acc delta w s steer_rate jerk
    const auto& th = a[2];
    const auto& v = a[3];
    y[0] = v * cos(th);
    y[1] = v * sin(th);
    y[2] = a[6];
    y[3] = a[4];
    y[4] = a[9];
    y[5] = a[8];
    y[6] = (v * tan(a[5]) / q[wheelbase] - a[6]) / q[lag];
    y[7] = v;
  });
  p.add_block("car", {"px", "py", "th", "v", "a", "delta", "w", "s"}, f,
              {"car.px", "car.py", "car.th", "car.v", "car.a", "car.delta", "car.w", "car.s",
               "u.steer_rate", "u.jerk"});
  return p;
}

/// Lateral: (py - y_ref)² + th² + steer_rate² weighted; |py| bounded; terminal (py - y_ref)².
inline Primitive tracker(const std::string& name = "tracker") {
  Primitive p(name, "lateral");
  const int yref = p.add_parameter("y_ref", 0.5);
  const int q = p.add_parameter("q_y", 2.0);
  const int ymax = p.add_parameter("y_max", 3.0);
  p.add_stage_cost("track", make_function<3, 1>([=](const auto* a, const double* k, auto* y) {
                     y[0] = k[q] * square(a[0] - k[yref]) + 0.5 * square(a[1]) + 0.1 * square(a[2]);
                   }),
                   {"car.py", "car.th", "u.steer_rate"});
  p.add_terminal_cost("final", make_function<1, 1>([=](const auto* a, const double* k, auto* y) {
                        y[0] = 10.0 * square(a[0] - k[yref]);
                      }),
                      {"car.py"});
  p.add_inequality("road", make_function<1, 2>([=](const auto* a, const double* k, auto* y) {
                     y[0] = a[0] - k[ymax];
                     y[1] = -k[ymax] - a[0];
                   }),
                   {"car.py"});
  return p;
}

/// Longitudinal: (v - v_ref)² + a² + jerk²; a ≤ a_max.
inline Primitive speed(const std::string& name = "speed") {
  Primitive p(name, "longitudinal");
  const int vref = p.add_parameter("v_ref", 10.0);
  const int amax = p.add_parameter("a_max", 2.0);
  p.add_stage_cost("speed", make_function<3, 1>([=](const auto* a, const double* k, auto* y) {
                     y[0] = square(a[0] - k[vref]) + 0.2 * square(a[1]) + 0.05 * square(a[2]);
                   }),
                   {"car.v", "car.a", "u.jerk"});
  p.add_inequality("accel", make_function<1, 1>([=](const auto* a, const double* k, auto* y) {
                     y[0] = a[0] - k[amax];
                   }),
                   {"car.a"});
  return p;
}

/// Safety: brings "agent/<id>" = [x, y, vx, vy] with constant velocity, keeps distance d_safe.
inline Primitive agent(int id) {
  const std::string block = "agent/" + std::to_string(id);
  Primitive p("agent(" + std::to_string(id) + ")");
  const int dsafe = p.add_parameter("d_safe", 2.0);
  p.add_block(block, {"x", "y", "vx", "vy"},
              make_function<2, 4>([](const auto* a, const double*, auto* y) {
                y[0] = a[0];
                y[1] = a[1];
                y[2] = 0.0 * a[0];
                y[3] = 0.0 * a[1];
              }),
              {block + ".vx", block + ".vy"});
  p.add_inequality("distance", make_function<4, 1>([=](const auto* a, const double* k, auto* y) {
                     y[0] = k[dsafe] - sqrt(square(a[0] - a[2]) + square(a[1] - a[3]) + 1e-9);
                   }),
                   {"car.px", "car.py", block + ".x", block + ".y"});
  p.add_stage_cost("closeness", make_function<4, 1>([](const auto* a, const double*, auto* y) {
                     y[0] = 0.01 / (1.0 + square(a[0] - a[2]) + square(a[1] - a[3]));
                   }),
                   {"car.px", "car.py", block + ".x", block + ".y"});
  return p;
}

/// No group: an equality th = c · w and nothing else.
inline Primitive coupling(const std::string& name = "coupling") {
  Primitive p(name);
  const int c = p.add_parameter("c", 0.3);
  p.add_equality("couple", make_function<2, 1>([=](const auto* a, const double* k, auto* y) {
                   y[0] = a[0] - k[c] * a[1];
                 }),
                 {"car.th", "car.w"});
  return p;
}

}  // namespace mpcb::ocp::testing

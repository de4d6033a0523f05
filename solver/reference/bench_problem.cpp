#include "solver/reference/bench_problem.hpp"

#include <string>

#include "ocp/test/test_primitives.hpp"

#include "solver/reference/verify_problems.hpp"

namespace mpcb::solver {

using ocp::make_function;
using ocp::Primitive;
using ocp::square;

/// Ego "ego" = [x, y, th, v, delta, a, w, s]: the kinematic bicycle of the verification problems
/// plus a first-order yaw-rate estimate w (ẇ = (v tan δ / L − w)/τ) and the travelled distance
/// s (ṡ = v), 8 states as the driving ego block. Inputs steer_rate, jerk.
Primitive driving_ego(double understeer) {
  Primitive p(understeer == 0.0 ? "kbm_shape" : "kbm_shape_understeer", "ego dynamics");
  const int wheelbase = p.add_parameter("wheelbase", 2.7);
  const int lag = p.add_parameter("yaw_lag", 0.2);
  const int kus = p.add_parameter("understeer", understeer);
  p.add_block("ego", {"x", "y", "th", "v", "delta", "a", "w", "s"},
              make_function<7, 8>([=](const auto* a, const double* q, auto* y) {
                // a = th v delta a w steer_rate jerk
                const auto yaw_rate = a[1] * tan(a[2]) / (q[wheelbase] * (1.0 + q[kus] * a[1] * a[1]));
                y[0] = a[1] * cos(a[0]);
                y[1] = a[1] * sin(a[0]);
                y[2] = yaw_rate;
                y[3] = a[3];
                y[4] = a[5];
                y[5] = a[6];
                y[6] = (yaw_rate - a[4]) / q[lag];
                y[7] = a[1];
              }),
              {"ego.th", "ego.v", "ego.delta", "ego.a", "ego.w", "u.steer_rate", "u.jerk"});
  return p;
}

/// Safety: "pv/<id>" = [x, y, vx, vy] at constant velocity. Each vehicle is covered by two
/// circles along its length (centres ±c from its reference point); every pair of circles keeps
/// d_safe: d_safe − ‖p_i − p_j‖ ≤ 0 (4 rows). A car in the next lane (3.5 m) is no violation, a
/// car ahead in the same lane is kept clear.
Primitive preceding_vehicle(int id) {
  const std::string block = "pv/" + std::to_string(id);
  Primitive p("pv(" + std::to_string(id) + ")");
  const int ds = p.add_parameter("d_safe", 2.0);
  const int c = p.add_parameter("circle_offset", 1.2);
  p.add_block(block, {"x", "y", "vx", "vy"},
              make_function<2, 4>([](const auto* a, const double*, auto* y) {
                y[0] = a[0];
                y[1] = a[1];
                y[2] = 0.0 * a[0];
                y[3] = 0.0 * a[1];
              }),
              {block + ".vx", block + ".vy"});
  p.add_inequality("circles", make_function<4, 4>([=](const auto* a, const double* k, auto* y) {
                     // a = ego.x ego.y pv.x pv.y; circles along the lane direction (the ego
                     // heading relative to the lane stays small)
                     for (int i = 0; i < 2; ++i) {
                       const auto ex = a[0] + (i == 0 ? -k[c] : k[c]);
                       for (int j = 0; j < 2; ++j) {
                         const auto px = a[2] + (j == 0 ? -k[c] : k[c]);
                         y[2 * i + j] = k[ds] - sqrt(square(ex - px) + square(a[1] - a[3]) + 1e-6);
                       }
                     }
                   }),
                   {"ego.x", "ego.y", block + ".x", block + ".y"});
  return p;
}

ScenarioProblem driving_shape_problem(int num_agents) {
  ScenarioProblem s;
  s.primitive = driving_ego(0.0) + verify::lane_tracking(0.0, 0.1) + verify::speed_tracking(12.0, 14.0);
  s.inputs = verify::bicycle_inputs();
  s.x0 = {0.0, 0.5, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < num_agents; ++i) {
    s.primitive = s.primitive + preceding_vehicle(i);
    const int lane = i % 3, row = i / 3;
    double x = 0.0, y = 0.0, vx = 10.0;
    switch (lane) {
      case 0: x = -10.0 + 15.0 * row; y = 3.5; vx = 11.0; break;   // left lane
      case 1: x = 12.0 + 15.0 * row; y = -3.5; vx = 9.0; break;    // right lane
      default: x = 40.0 + 25.0 * row; y = 0.0; vx = 12.0; break;   // ahead in the ego lane
    }
    s.x0.insert(s.x0.end(), {x, y, vx, 0.0});
  }
  return s;
}

ScenarioProblem test_driving_problem(int num_agents) {
  namespace tp = ocp::testing;
  ScenarioProblem s;
  s.primitive = tp::vehicle() + tp::tracker() + tp::speed();
  s.inputs = tp::two_inputs();
  s.x0 = {0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < num_agents; ++i) {
    s.primitive = s.primitive + tp::agent(i);
    const int lane = i % 3, row = i / 3;
    const double x = lane == 0 ? -10.0 + 15.0 * row : lane == 1 ? 12.0 + 15.0 * row : 30.0 + 20.0 * row;
    const double y = lane == 0 ? 4.0 : lane == 1 ? -3.0 : 0.5;
    s.x0.insert(s.x0.end(), {x, y, lane == 0 ? 11.0 : lane == 1 ? 9.0 : 10.5, 0.0});
  }
  return s;
}

ProblemFactory default_problem_factory() { return driving_shape_problem; }

}  // namespace mpcb::solver

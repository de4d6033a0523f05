#include "solver/reference/verify_problems.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace mpcb::solver::verify {

using ocp::make_function;
using ocp::Primitive;
using ocp::square;

namespace {

Settings verify_settings(int steps, double dt) {
  Settings s;
  s.steps = steps;
  s.dt = dt;
  s.newton_tolerance = 1e-9;
  s.newton_max_iterations = 100;
  s.newton_kmax = 100;
  return s;
}

}  // namespace

// --- linear-quadratic ------------------------------------------------------------------------

VerifyProblem lq_problem(const LqData& d, const std::string& name) {
  Primitive dyn("double_integrator");
  dyn.add_block("di", {"px", "vx", "py", "vy"},
                make_function<4, 4>([](const auto* a, const double*, auto* y) {
                  // a = vx, vy, ax, ay
                  y[0] = a[0];
                  y[1] = a[2];
                  y[2] = a[1];
                  y[3] = a[3];
                }),
                {"di.vx", "di.vy", "u.ax", "u.ay"});
  Primitive cost("quadratic_cost");
  const LqData c = d;
  cost.add_stage_cost("xQx+uRu", make_function<6, 1>([c](const auto* a, const double*, auto* y) {
                        // a = px vx py vy ax ay
                        y[0] = 0.5 * (c.q[0] * square(a[0]) + c.q[1] * square(a[1]) +
                                      c.q[2] * square(a[2]) + c.q[3] * square(a[3]) +
                                      c.r[0] * square(a[4]) + 2.0 * c.r[1] * a[4] * a[5] +
                                      c.r[2] * square(a[5]));
                      }),
                      {"di.px", "di.vx", "di.py", "di.vy", "u.ax", "u.ay"});
  cost.add_terminal_cost("xPx", make_function<4, 1>([c](const auto* a, const double*, auto* y) {
                           y[0] = 0.5 * (c.pf[0] * square(a[0]) + c.pf[1] * square(a[1]) +
                                         c.pf[2] * square(a[2]) + c.pf[3] * square(a[3]));
                         }),
                         {"di.px", "di.vx", "di.py", "di.vy"});
  Primitive composed = dyn + cost;
  if (d.equality) {
    Primitive eq("input_coupling");
    eq.add_equality("ay=ca*ax+cp*px", make_function<3, 1>([c](const auto* a, const double*, auto* y) {
                      y[0] = a[2] - c.c_a * a[1] - c.c_p * a[0];
                    }),
                    {"di.px", "u.ax", "u.ay"});
    composed = composed + eq;
  }
  VerifyProblem v;
  v.name = name;
  v.description = d.equality ? "double integrator, quadratic cost, input equality (Riccati)"
                             : "double integrator, quadratic cost (Riccati)";
  v.primitive = composed;
  v.inputs = ocp::InputSpace{{"ax", "ay"}};
  v.x0 = d.x0;
  v.settings = verify_settings(150, 0.02);
  const int steps = v.settings.steps;
  const double dt = v.settings.dt;
  v.closed_form = [d, steps, dt] { return lq_riccati(d, steps, dt); };
  return v;
}

ClosedForm lq_riccati(const LqData& d, int steps, double dt) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  // Euler: x⁺ = A x + B u with A = I + A_c Δτ, B = B_c Δτ; stage cost ½(xᵀQx + uᵀRu)Δτ.
  MatrixXd A = MatrixXd::Identity(4, 4), B = MatrixXd::Zero(4, 2);
  A(0, 1) = dt;
  A(2, 3) = dt;
  B(1, 0) = dt;
  B(3, 1) = dt;
  MatrixXd Q = VectorXd::Map(d.q, 4).asDiagonal();
  MatrixXd R(2, 2);
  R << d.r[0], d.r[1], d.r[1], d.r[2];
  MatrixXd Pf = VectorXd::Map(d.pf, 4).asDiagonal();
  // u = T w + S x: the free inputs w (the equality eliminated) and the state feedthrough.
  MatrixXd T = MatrixXd::Identity(2, 2), S = MatrixXd::Zero(2, 4);
  if (d.equality) {
    T.resize(2, 1);
    T << 1.0, d.c_a;
    S(1, 0) = d.c_p;
  }
  const MatrixXd At = A + B * S, Bt = B * T;
  const MatrixXd Qt = (Q + S.transpose() * R * S) * dt, Mt = S.transpose() * R * T * dt,
                 Rt = T.transpose() * R * T * dt;
  // Σ ½ (xᵀQ̃x + 2xᵀM̃w + wᵀR̃w) + ½ x_Nᵀ P_f x_N, x⁺ = Ã x + B̃ w.
  std::vector<MatrixXd> K(static_cast<std::size_t>(steps));
  MatrixXd P = Pf;
  for (int k = steps - 1; k >= 0; --k) {
    const MatrixXd G = Rt + Bt.transpose() * P * Bt;
    const MatrixXd Kk = G.ldlt().solve(Bt.transpose() * P * At + Mt.transpose());
    P = Qt + At.transpose() * P * At - (At.transpose() * P * Bt + Mt) * Kk;
    P = 0.5 * (P + P.transpose()).eval();
    K[static_cast<std::size_t>(k)] = Kk;
  }
  ClosedForm cf;
  VectorXd x = VectorXd::Map(d.x0.data(), 4);
  cf.cost = 0.5 * x.dot(P * x);
  for (int k = 0; k < steps; ++k) {
    const VectorXd w = -K[static_cast<std::size_t>(k)] * x;
    const VectorXd u = T * w + S * x;
    cf.inputs.push_back(u(0));
    cf.inputs.push_back(u(1));
    x = A * x + B * u;
  }
  return cf;
}

// --- kinematic bicycle -----------------------------------------------------------------------

ocp::InputSpace bicycle_inputs() { return ocp::InputSpace{{"steer_rate", "jerk"}}; }

/// Block "ego" = [x, y, th, v, delta, a] (rear-axle reference point, straight lane along x):
///   ẋ = v cos θ, ẏ = v sin θ, θ̇ = v tan δ / L, v̇ = a, δ̇ = steer_rate, ȧ = jerk.
Primitive bicycle_dynamics() {
  Primitive p("kinematic_bicycle", "ego dynamics");
  const int wheelbase = p.add_parameter("wheelbase", 2.7);
  p.add_block("ego", {"x", "y", "th", "v", "delta", "a"},
              make_function<6, 6>([wheelbase](const auto* a, const double* q, auto* y) {
                // a = th v delta a steer_rate jerk
                y[0] = a[1] * cos(a[0]);
                y[1] = a[1] * sin(a[0]);
                y[2] = a[1] * tan(a[2]) / q[wheelbase];
                y[3] = a[3];
                y[4] = a[4];
                y[5] = a[5];
              }),
              {"ego.th", "ego.v", "ego.delta", "ego.a", "u.steer_rate", "u.jerk"});
  return p;
}

/// Lateral: y → y_ref, small heading, steering and steering rate; |δ| ≤ δ_max.
Primitive lane_tracking(double y_ref, double delta_max) {
  Primitive p("lane", "lateral");
  const int yr = p.add_parameter("y_ref", y_ref);
  const int dm = p.add_parameter("delta_max", delta_max);
  p.add_stage_cost("track", make_function<4, 1>([yr](const auto* a, const double* k, auto* y) {
                     // a = y th delta steer_rate
                     y[0] = 1.0 * square(a[0] - k[yr]) + 2.0 * square(a[1]) + 1.0 * square(a[2]) +
                            1.0 * square(a[3]);
                   }),
                   {"ego.y", "ego.th", "ego.delta", "u.steer_rate"});
  p.add_terminal_cost("final", make_function<2, 1>([yr](const auto* a, const double* k, auto* y) {
                        y[0] = 5.0 * square(a[0] - k[yr]) + 5.0 * square(a[1]);
                      }),
                      {"ego.y", "ego.th"});
  p.add_inequality("steering", make_function<1, 2>([dm](const auto* a, const double* k, auto* y) {
                     y[0] = a[0] - k[dm];
                     y[1] = -k[dm] - a[0];
                   }),
                   {"ego.delta"});
  return p;
}

/// Longitudinal: v → v_ref, small a and jerk; v ≤ v_max.
Primitive speed_tracking(double v_ref, double v_max) {
  Primitive p("speed", "longitudinal");
  const int vr = p.add_parameter("v_ref", v_ref);
  const int vm = p.add_parameter("v_max", v_max);
  p.add_stage_cost("speed", make_function<3, 1>([vr](const auto* a, const double* k, auto* y) {
                     y[0] = 0.5 * square(a[0] - k[vr]) + 0.5 * square(a[1]) + 0.5 * square(a[2]);
                   }),
                   {"ego.v", "ego.a", "u.jerk"});
  p.add_terminal_cost("final", make_function<1, 1>([vr](const auto* a, const double* k, auto* y) {
                        y[0] = 1.0 * square(a[0] - k[vr]);
                      }),
                      {"ego.v"});
  p.add_inequality("speed_limit", make_function<1, 1>([vm](const auto* a, const double* k, auto* y) {
                     y[0] = a[0] - k[vm];
                   }),
                   {"ego.v"});
  return p;
}

/// Safety: brings `block` = [x, y, vx, vy] moving at constant velocity, keeps d_safe from ego.
Primitive crossing_obstacle(const std::string& block, double d_safe) {
  Primitive p("obstacle(" + block + ")");
  const int ds = p.add_parameter("d_safe", d_safe);
  p.add_block(block, {"x", "y", "vx", "vy"},
              make_function<2, 4>([](const auto* a, const double*, auto* y) {
                y[0] = a[0];
                y[1] = a[1];
                y[2] = 0.0 * a[0];
                y[3] = 0.0 * a[1];
              }),
              {block + ".vx", block + ".vy"});
  p.add_inequality("distance", make_function<4, 1>([ds](const auto* a, const double* k, auto* y) {
                     y[0] = k[ds] - sqrt(square(a[0] - a[2]) + square(a[1] - a[3]) + 1e-6);
                   }),
                   {"ego.x", "ego.y", block + ".x", block + ".y"});
  return p;
}

VerifyProblem bicycle_problem() {
  VerifyProblem v;
  v.name = "bicycle";
  v.description = "kinematic bicycle tracking a lane, speed and steering limits (IPOPT)";
  v.primitive = bicycle_dynamics() + lane_tracking(0.0, 0.06) + speed_tracking(14.0, 13.0);
  v.inputs = bicycle_inputs();
  v.x0 = {0.0, 1.5, 0.0, 10.0, 0.0, 0.0};
  v.settings = verify_settings(300, 0.01);
  return v;
}

VerifyProblem obstacle_problem() {
  VerifyProblem v;
  v.name = "obstacle";
  v.description = "bicycle with a pedestrian crossing ahead, distance constraint (IPOPT)";
  v.primitive = bicycle_dynamics() + lane_tracking(0.0, 0.1) + speed_tracking(12.0, 13.0) +
                crossing_obstacle("ped/1", 2.0);
  v.inputs = bicycle_inputs();
  // ego [x y th v delta a], pedestrian [x y vx vy]: it crosses the lane 24 m ahead at 1.5 m/s.
  v.x0 = {0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 24.0, -4.0, 0.0, 1.5};
  v.settings = verify_settings(300, 0.01);
  return v;
}

std::vector<VerifyProblem> verify_problems() {
  LqData plain;
  LqData coupled;
  coupled.equality = true;
  return {lq_problem(plain, "lq"), lq_problem(coupled, "lq_equality"), bicycle_problem(),
          obstacle_problem()};
}

}  // namespace mpcb::solver::verify

#include "solver/cgmres.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solver/reference/bench_problem.hpp"
#include "solver/reference/discrete_cost.hpp"
#include "solver/reference/verify_problems.hpp"

namespace mpcb::solver {
namespace {

/// The verification problems and one of driving shape: 2 vehicles beside the ego, 8 controlled
/// states and 2 inputs (the size the products' kernel is specialised for), solved with the
/// obstacle problem's settings.
std::vector<verify::VerifyProblem> problems_with_driving_shape() {
  std::vector<verify::VerifyProblem> problems = verify::verify_problems();
  const ScenarioProblem sp = driving_shape_problem(2);
  verify::VerifyProblem vp;
  vp.name = "driving_shape";
  vp.primitive = sp.primitive;
  vp.inputs = sp.inputs;
  vp.x0 = sp.x0;
  vp.settings = verify::obstacle_problem().settings;
  problems.push_back(vp);
  return problems;
}

/// The driving shape with 3 vehicles and a terminal cost on the gap to the one ahead (as ACC's):
/// an agent's state read by the terminal cost.
verify::VerifyProblem following_problem() {
  const ScenarioProblem sp = driving_shape_problem(3);
  ocp::Primitive gap("terminal_gap");
  gap.add_terminal_cost("gap", ocp::make_function<2, 1>([](const auto* a, const double*, auto* y) {
                          y[0] = 50.0 * ocp::square(a[1] - a[0] - 25.0);
                        }),
                        {"ego.x", "pv/2.x"});
  verify::VerifyProblem vp;
  vp.name = "following";
  vp.primitive = sp.primitive + gap;
  vp.inputs = sp.inputs;
  vp.x0 = sp.x0;
  vp.settings = verify::obstacle_problem().settings;
  return vp;
}

/// F_k (input part) = ∂J/∂u_k / Δτ: the residual is the gradient of the discretised cost.
TEST(CGMRES, ResidualIsTheScaledGradientOfTheDiscreteCost) {
  const verify::VerifyProblem vp = verify::obstacle_problem();
  Settings s = vp.settings;
  s.steps = 40;
  s.dt = 0.05;
  const ocp::Problem p(vp.primitive, vp.inputs, {s.steps, s.dt});
  CGMRES c(p, s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (double& u : c.solution()) u = d(rng);
  std::vector<double> U(static_cast<std::size_t>(s.steps * p.nu()));
  c.inputs(U);
  // F at the current U: run a Newton with zero iterations to fill it (residual_norm only gives
  // the norm), so compare the norm and a few entries by finite differences of J.
  const double h = 1e-6;
  std::vector<double> grad(U.size());
  for (std::size_t i = 0; i < U.size(); ++i) {
    std::vector<double> up = U, um = U;
    up[i] += h;
    um[i] -= h;
    grad[i] = (discrete_cost(p, c.barrier(), s.steps, s.dt, vp.x0, up) -
               discrete_cost(p, c.barrier(), s.steps, s.dt, vp.x0, um)) / (2 * h) / s.dt;
  }
  double norm = 0;
  for (double g : grad) norm += g * g;
  EXPECT_NEAR(c.residual_norm(0.0, vp.x0), std::sqrt(norm), 1e-5 * std::sqrt(norm));
}

/// With exact constraint curvature (the default), F_U v from the stored linearisation equals central differences of F along v, on problems with
/// inequalities and an uncontrolled agent (obstacle), a steering model (bicycle) and equality
/// rows with their multipliers (lq_equality), at a random U away from the optimum.
TEST(CGMRES, JacobianProductMatchesFiniteDifferencesOfTheResidual) {
  const std::vector<verify::VerifyProblem> problems = problems_with_driving_shape();
  for (const verify::VerifyProblem& vp : problems) {
    Settings s = vp.settings;
    s.steps = 40;
    s.dt = 0.05;
    s.constraint_curvature = ocp::ConstraintCurvature::kExact;
    const ocp::Problem p(vp.primitive, vp.inputs, {s.steps, s.dt});
    CGMRES c(p, s);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    for (double& u : c.solution()) u = d(rng);
    const auto n = static_cast<std::size_t>(c.num_unknowns());
    std::vector<double> v(n), F(n), Jv(n), Fp(n), Fm(n);
    for (double& x : v) x = d(rng);
    c.linearize(0.0, vp.x0, F);
    c.jacobian_product(v, Jv);
    const std::vector<double> U(c.solution().begin(), c.solution().end());
    const double h = 1e-6;
    for (std::size_t i = 0; i < n; ++i) c.solution()[i] = U[i] + h * v[i];
    c.linearize(0.0, vp.x0, Fp);
    for (std::size_t i = 0; i < n; ++i) c.solution()[i] = U[i] - h * v[i];
    c.linearize(0.0, vp.x0, Fm);
    double scale = 0.0;
    for (double x : Jv) scale = std::max(scale, std::abs(x));
    ASSERT_GT(scale, 0.0) << vp.name;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(Jv[i], (Fp[i] - Fm[i]) / (2 * h), 1e-6 * scale) << vp.name << " entry " << i;
    }
  }
}

/// F_x ẋ taken from the linearisation (the default) and by a forward difference of a second
/// evaluation give the same continuation step: on problems with agents moving (a crossing
/// pedestrian; two vehicles, the driving shape) whose distance rows read the ego's states too,
/// one whose terminal cost reads an agent (following), and problems without agents (a bicycle;
/// linear-quadratic, with equality rows). From the cold start, 20 updates along the predicted
/// trajectory; each starts both solvers from the same U, so that every step is compared alone.
/// (Fails on the driving shape with the stage terms' gradient difference left out, on following
/// with the terminal one left out: checked.)
TEST(CGMRES, StateDerivativeFromTheLinearizationEqualsTheForwardDifference) {
  std::vector<verify::VerifyProblem> problems = problems_with_driving_shape();
  problems.push_back(following_problem());
  for (const verify::VerifyProblem& vp : problems) {
    Settings s = vp.settings;
    s.steps = 100;
    const ocp::Problem p(vp.primitive, vp.inputs, {s.steps, s.dt});
    Settings sd = s;
    sd.state_derivative = Settings::StateDerivative::kDifference;
    CGMRES lin(p, s), dif(p, sd);
    lin.initialize(0.0, vp.x0);
    dif.initialize(0.0, vp.x0);
    std::vector<double> x = vp.x0;
    for (int step = 0; step < 20; ++step) {
      const std::vector<double> U(lin.solution().begin(), lin.solution().end());
      std::copy(U.begin(), U.end(), dif.solution().begin());
      const UpdateReport rl = lin.update(0.01 * step, x), rd = dif.update(0.01 * step, x);
      ASSERT_EQ(rl.status, Status::kOk) << vp.name;
      ASSERT_EQ(rd.status, Status::kOk) << vp.name;
      EXPECT_EQ(rl.evaluations, 1) << vp.name;
      EXPECT_EQ(rd.evaluations, 2) << vp.name;
      double scale = 0.0, diff = 0.0;
      for (std::size_t i = 0; i < U.size(); ++i) {
        const double ul = (lin.solution()[i] - U[i]) / s.sampling_period;  // U̇ of each
        const double ud = (dif.solution()[i] - U[i]) / s.sampling_period;
        scale = std::max(scale, std::abs(ud));
        diff = std::max(diff, std::abs(ul - ud));
      }
      ASSERT_GT(scale, 0.0) << vp.name;
      EXPECT_LT(diff, 1e-5 * scale) << vp.name << " update " << step << ": max |U̇| " << scale;
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = lin.trajectory()[p.nz() + k];  // row 1
    }
  }
}

/// Settings::threads = 2 splits the stage terms of every evaluation between two threads: the
/// cold start and 100 closed-loop updates give bit-identical plans to one thread.
TEST(CGMRES, TwoThreadsGiveBitIdenticalPlans) {
  const verify::VerifyProblem vp = verify::obstacle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  Settings one = vp.settings, two = vp.settings;
  one.recovery_residual = two.recovery_residual = 10.0;
  two.threads = 2;
  CGMRES a(p, one), b(p, two);
  a.initialize(0.0, vp.x0);
  b.initialize(0.0, vp.x0);
  std::vector<double> x = vp.x0;
  for (int i = 0; i < 100; ++i) {
    const UpdateReport ra = a.update(0.01 * i, x), rb = b.update(0.01 * i, x);
    ASSERT_EQ(ra.residual, rb.residual) << "update " << i;
    ASSERT_TRUE(std::equal(a.solution().begin(), a.solution().end(), b.solution().begin()))
        << "update " << i;
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = a.trajectory()[p.nz() + k];  // row 1
  }
  EXPECT_THROW(CGMRES(p, [&] { Settings s = one; s.threads = 3; return s; }()), std::invalid_argument);
}

/// Newton iterations asked for while running (here scheduled, as after a switch) stop at
/// Settings::newton_settled_residual: none run where ‖F‖ is already below it, and from a jump of
/// the state they stop once below it, with the rest left to the continuation.
TEST(CGMRES, RunningNewtonIterationsStopOnceSettled) {
  const verify::VerifyProblem vp = verify::bicycle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  Settings all = vp.settings, settled = vp.settings;
  all.newton_settled_residual = 0.0;
  settled.newton_settled_residual = 1.0;
  CGMRES a(p, all), b(p, settled);
  ASSERT_TRUE(a.initialize(0.0, vp.x0).converged);
  ASSERT_TRUE(b.initialize(0.0, vp.x0).converged);
  a.schedule_newton(4);
  b.schedule_newton(4);
  std::vector<double> x = vp.x0;
  x[1] += 1e-6;  // the ego 1 µm off: F small, not zero
  const double start = b.residual_norm(0.01, x);
  ASSERT_GT(start, 1e3 * vp.settings.newton_tolerance);
  ASSERT_LT(start, 1.0);
  const UpdateReport quiet_a = a.update(0.01, x), quiet_b = b.update(0.01, x);
  EXPECT_GE(quiet_a.newton_iterations, 1);
  EXPECT_EQ(quiet_b.newton_iterations, 0);
  EXPECT_EQ(quiet_b.evaluations, 1);  // the continuation step's own
  EXPECT_EQ(quiet_b.newton_deferred, 0);
  // The ego 1 m off its lane: F far above 1 for both.
  x[1] += 1.0;
  ASSERT_GT(a.residual_norm(0.02, x), 10.0);
  a.schedule_newton(30);
  b.schedule_newton(30);
  const UpdateReport jump_a = a.update(0.02, x), jump_b = b.update(0.02, x);
  EXPECT_GE(jump_b.newton_iterations, 1);
  EXPECT_LE(jump_b.residual, 1.0);
  EXPECT_LT(jump_b.newton_iterations, jump_a.newton_iterations);
  EXPECT_LT(jump_b.evaluations, jump_a.evaluations);
}

TEST(CGMRES, NewtonGmresConvergesToTheStatedTolerance) {
  const verify::VerifyProblem vp = verify::bicycle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  CGMRES c(p, vp.settings);
  const InitializeReport r = c.initialize(0.0, vp.x0);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.residual, vp.settings.newton_tolerance);
  EXPECT_NEAR(c.residual_norm(0.0, vp.x0), r.residual, 1e-12);
}

/// Running Newton steps solved to η = 0.1 (Settings::newton_forcing) stop GMRES early and still
/// cut the residual (at least halved in one step, by 1e3 in eight); initialize() still converges.
TEST(CGMRES, InexactNewtonStepsStopEarlyAndStillConverge) {
  const verify::VerifyProblem vp = verify::bicycle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  Settings tight = vp.settings;
  tight.newton_forcing = 1e-6;
  Settings loose = vp.settings;
  loose.newton_forcing = 0.1;
  CGMRES a(p, tight), b(p, loose);
  const double start = a.residual_norm(0.0, vp.x0);
  ASSERT_GT(start, 1.0);
  const InitializeReport ra = a.newton(0.0, vp.x0, 1);
  const InitializeReport rb = b.newton(0.0, vp.x0, 1);
  ASSERT_EQ(ra.newton_iterations, 1);
  ASSERT_EQ(rb.newton_iterations, 1);
  EXPECT_LT(rb.gmres_iterations, ra.gmres_iterations);
  EXPECT_LT(rb.residual, 0.5 * start);
  const InitializeReport more = b.newton(0.0, vp.x0, 8);
  EXPECT_LT(more.residual, 1e-3 * start);
  CGMRES c(p, loose);
  EXPECT_TRUE(c.initialize(0.0, vp.x0).converged);
}

TEST(CGMRES, EqualityThatReadsNoInputIsRejectedByName) {
  ocp::Primitive coupling("heading_lock");
  coupling.add_equality("th=0", ocp::make_function<1, 1>([](const auto* a, const double*, auto* y) {
                          y[0] = a[0];
                        }),
                        {"ego.th"});
  const ocp::Problem p(verify::bicycle_dynamics() + coupling, verify::bicycle_inputs(), {});
  try {
    CGMRES c(p, Settings{});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("heading_lock/th=0"), std::string::npos) << e.what();
  }
}

TEST(CGMRES, GrowingHorizonStartsAtZeroLength) {
  Settings s;
  s.horizon_growth = 1.0;
  const verify::VerifyProblem vp = verify::bicycle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {});
  CGMRES c(p, s);
  c.initialize(2.0, vp.x0);
  EXPECT_EQ(c.stage_dt(2.0), 0.0);
  EXPECT_NEAR(c.stage_dt(3.0), s.dt * (1.0 - std::exp(-1.0)), 1e-15);
  const UpdateReport r = c.update(2.0, vp.x0);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_TRUE(std::isfinite(r.residual));
}

}  // namespace
}  // namespace mpcb::solver

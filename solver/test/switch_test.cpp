// Problem switches: an agent primitive added and removed, the ego dynamics swapped; U is carried,
// multipliers follow their primitive, ‖F‖ stays bounded, and no allocation happens once every
// shape was seen.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/reference/bench_problem.hpp"
#include "solver/cgmres.hpp"
#include "solver/reference/verify_problems.hpp"
#include "ocp/test/allocation_counter.hpp"

namespace mpcb::solver {
namespace {

/// A user primitive with an equality that reads an input: jerk = −2 a (multipliers to carry).
ocp::Primitive jerk_law() {
  ocp::Primitive p("jerk_law");
  p.add_equality("jerk=-2a", ocp::make_function<2, 1>([](const auto* a, const double*, auto* y) {
                   y[0] = a[1] + 2.0 * a[0];
                 }),
                 {"ego.a", "u.jerk"});
  return p;
}

struct World {
  std::vector<double> ego{0.0, 0.5, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  std::vector<double> agent{25.0, 3.5, 9.0, 0.0};  // left lane, slower
  std::vector<double> x;
  const std::vector<double>& state(const ocp::Problem& p) {
    x.clear();  // capacity kept after the first call
    x.insert(x.end(), ego.begin(), ego.end());
    if (p.nx() > 8) x.insert(x.end(), agent.begin(), agent.end());
    return x;
  }
  void step(const ocp::Problem& p, std::span<const double> u) {
    double z[16] = {}, f[16] = {};
    std::copy(ego.begin(), ego.end(), z);
    std::copy(u.begin(), u.end(), z + p.nx());
    if (p.nx() > 8) std::copy(agent.begin(), agent.end(), z + 8);
    p.dynamics(z, f);
    for (int i = 0; i < 8; ++i) ego[static_cast<std::size_t>(i)] += 0.01 * f[i];
    agent[0] += 0.01 * agent[2];
  }
};

TEST(Switch, AddRemoveAgentAndSwapDynamicsWithoutRestartOrAllocation) {
  const auto base = [](double understeer) {
    return driving_ego(understeer) + verify::lane_tracking(0.0, 0.1) +
           verify::speed_tracking(12.0, 14.0) + jerk_law();
  };
  const ocp::InputSpace in = verify::bicycle_inputs();
  const ocp::Problem alone(base(0.0), in, {});
  const ocp::Problem with_agent(base(0.0) + preceding_vehicle(3), in, {});
  const ocp::Problem swapped(base(2e-3) + preceding_vehicle(3), in, {});
  ASSERT_EQ(with_agent.nx(), 12);
  ASSERT_EQ(alone.nh(), 1);

  Settings s;
  World w;
  CGMRES c(alone, s);
  ASSERT_TRUE(c.initialize(0.0, w.state(alone)).converged);
  const ocp::Problem* sequence[] = {&with_agent, &alone, &with_agent, &swapped, &alone, &swapped};
  double t = 0.0;
  double max_residual = 0.0;
  long allocations = 0;
  for (int round = 0; round < 2; ++round) {
    for (const ocp::Problem* p : sequence) {
      // Inputs are carried over, the multiplier of jerk_law follows its member.
      std::vector<double> before(c.solution().begin(), c.solution().begin() + 3);
      const long a0 = mpcb::testing::allocations();
      c.switch_problem(*p);
      if (round == 1) allocations += mpcb::testing::allocations() - a0;
      EXPECT_EQ(c.solution()[0], before[0]);
      EXPECT_EQ(c.solution()[1], before[1]);
      EXPECT_EQ(c.solution()[2], before[2]);  // ν of jerk_law at stage 0
      for (int i = 0; i < 100; ++i, t += 0.01) {
        const std::vector<double>& x = w.state(*p);
        const long a1 = mpcb::testing::allocations();
        const UpdateReport r = c.update(t, x);
        if (round == 1) allocations += mpcb::testing::allocations() - a1;
        ASSERT_EQ(r.status, Status::kOk) << "t = " << t;
        if (round == 1 && i > 0) max_residual = std::max(max_residual, r.residual);
        w.step(*p, c.input());
      }
    }
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_LT(max_residual, 10.0);  // second round (the first holds the initial transient)

  // The counter works.
  const long a2 = mpcb::testing::allocations();
  CGMRES other(alone, s);
  EXPECT_GT(mpcb::testing::allocations() - a2, 0);
}

TEST(Switch, UpdateAllocatesNothing) {
  const ScenarioProblem sp = driving_shape_problem(4);
  const ocp::Problem p(sp.primitive, sp.inputs, {});
  CGMRES c(p, Settings{});
  c.initialize(0.0, sp.x0);
  const long a0 = mpcb::testing::allocations();
  for (int i = 0; i < 20; ++i) c.update(0.01 * i, sp.x0);
  c.newton(0.2, sp.x0, 2);
  EXPECT_EQ(mpcb::testing::allocations() - a0, 0);
}

/// Settings::evaluation_budget: Newton iterations scheduled beyond it (a task change asks for
/// more than fit) wait for the next updates, no update evaluates more than the budget, and the
/// same scheduled work without a budget happens in one update that is well above it.
TEST(EvaluationBudget, NoUpdateExceedsItAndNewtonIterationsThatDoNotFitCarryOver) {
  const verify::VerifyProblem vp = verify::obstacle_problem();
  const ocp::Problem p(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  const auto run = [&](int budget, int& first_evaluations, bool& deferred_seen) {
    Settings s = vp.settings;  // with the builder's recovery and inexact Newton steps
    s.newton_forcing = 0.1;
    s.recovery_residual = 10.0;
    s.restart_residual = 1e4;
    s.evaluation_budget = budget;
    CGMRES c(p, s);
    c.initialize(0.0, vp.x0);
    for (double& u : c.solution()) u += 0.05;  // off the optimum, as after a task change
    c.schedule_newton(8);
    deferred_seen = false;
    int last_deferred = 8;
    double last_residual = 0.0;
    for (int i = 0; i < 30; ++i) {
      const UpdateReport r = c.update(0.01 * i, vp.x0);
      if (i == 0) first_evaluations = r.evaluations;
      if (budget > 0) EXPECT_LE(r.evaluations, budget) << "update " << i;
      EXPECT_EQ(r.status, Status::kOk) << "update " << i << " budget " << budget << " residual " << r.residual << " evaluations " << r.evaluations << " newton " << r.newton_iterations;
      EXPECT_LE(r.newton_deferred, last_deferred) << "update " << i;
      deferred_seen = deferred_seen || r.newton_deferred > 0;
      last_deferred = r.newton_deferred;
      last_residual = r.residual;
    }
    EXPECT_EQ(last_deferred, 0);
    return last_residual;
  };
  int bounded_first = 0, unbounded_first = 0;
  bool bounded_deferred = false, unbounded_deferred = false;
  const double bounded = run(12, bounded_first, bounded_deferred);
  const double unbounded = run(0, unbounded_first, unbounded_deferred);
  EXPECT_TRUE(bounded_deferred);
  EXPECT_FALSE(unbounded_deferred);
  EXPECT_GT(unbounded_first, 12);
  // Both end tracking the optimum (the state is held, so the continuation has a moving target).
  EXPECT_LT(bounded, 10.0);
  EXPECT_LT(unbounded, 10.0);
}

}  // namespace
}  // namespace mpcb::solver

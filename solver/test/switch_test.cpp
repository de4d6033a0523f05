// Problem switches: an agent primitive added and removed, the ego dynamics swapped; U is carried,
// multipliers follow their primitive, ‖F‖ stays bounded, and no allocation happens once every
// shape was seen.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/bench_problem.hpp"
#include "solver/cgmres.hpp"
#include "solver/verify/verify_problems.hpp"
#include "ocp/test/allocation_counter.hpp"

namespace mpcb::solver {
namespace {

/// A user primitive with an equality that reads an input: jerk = −2 a (multipliers to carry).
ocp::Primitive jerk_law() {
  ocp::Primitive p("jerk_law", ocp::Category::kUser);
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
  const ocp::Problem p(sp.primitive, sp.inputs, {}, sp.rules);
  CGMRES c(p, Settings{});
  c.initialize(0.0, sp.x0);
  const long a0 = mpcb::testing::allocations();
  for (int i = 0; i < 20; ++i) c.update(0.01 * i, sp.x0);
  c.newton(0.2, sp.x0, 2);
  EXPECT_EQ(mpcb::testing::allocations() - a0, 0);
}

}  // namespace
}  // namespace mpcb::solver

// Evaluation of a closed problem must not touch the heap: count every operator new.
#include <gtest/gtest.h>

#include "ocp/test/test_primitives.hpp"
#include "ocp/test/allocation_counter.hpp"

namespace mpcb::ocp {
namespace {

struct QuadraticPenalty {
  void operator()(double g, int, double& psi, double& slope) const {
    psi = g > 0 ? g * g : 0.0;
    slope = g > 0 ? 2 * g : 0.0;
  }
};

TEST(Allocation, EvaluationAllocatesNothing) {
  Primitive p = testing::vehicle() + testing::tracker() + testing::speed() + testing::coupling();
  for (int i = 0; i < 14; ++i) p = p + testing::agent(i);
  Problem prob(p, testing::two_inputs(), {});
  std::vector<double> z(static_cast<std::size_t>(prob.nz()), 0.3), f(static_cast<std::size_t>(prob.nx())),
      lambda(f.size(), 0.1), grad(z.size()), g(static_cast<std::size_t>(prob.ng())), mu(g.size(), 0.2),
      h(static_cast<std::size_t>(prob.nh())), nu(h.size(), 0.5),
      jf(static_cast<std::size_t>(prob.nx() * prob.nz()));
  const QuadraticPenalty pen;

  std::vector<double> Z(static_cast<std::size_t>(300 * prob.nz()), 0.3), G(Z.size());
  const long before = mpcb::testing::allocations();
  for (int k = 0; k < 300; ++k) {
    prob.dynamics(z.data(), f.data());
    prob.dynamics(z.data(), f.data(), Blocks::kControlled);
    prob.dynamics_vjp(z.data(), lambda.data(), grad.data());
    prob.dynamics_linearize(z.data(), f.data(), jf.data(), Blocks::kControlled);
    prob.dynamics_packed_vjp(jf.data(), lambda.data(), grad.data(), Blocks::kControlled);
    prob.dynamics_jacobian(z.data(), jf.data());
    (void)prob.stage_cost(z.data());
    prob.stage_cost_gradient(z.data(), grad.data());
    (void)prob.terminal_cost(z.data());
    prob.terminal_cost_gradient(z.data(), grad.data());
    prob.inequalities(z.data(), g.data());
    prob.inequality_vjp(z.data(), mu.data(), grad.data());
    (void)prob.penalized_inequalities(z.data(), pen, grad.data());
    prob.equalities(z.data(), h.data());
    prob.equality_vjp(z.data(), nu.data(), grad.data());
    prob.set_parameter(0, 2.7);
  }
  // The batched stage gradients, over a horizon of stages.
  (void)prob.stage_gradients(300, Z.data(), prob.nz(), pen, G.data(), prob.nz());
  (void)prob.stage_gradients(300, Z.data(), prob.nz(), pen, G.data(), prob.nz(), Directions::kControlled);
  EXPECT_EQ(mpcb::testing::allocations() - before, 0);

  // The counter works: closing a problem does allocate.
  const long before_close = mpcb::testing::allocations();
  Problem again(p, testing::two_inputs(), {});
  EXPECT_GT(mpcb::testing::allocations() - before_close, 0);
}

}  // namespace
}  // namespace mpcb::ocp

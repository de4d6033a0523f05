// The control loop's work on a composed problem of library primitives must not touch the heap:
// writing the curvature and evaluating f, J, g with their derivatives. Counts every operator new.
#include <gtest/gtest.h>

#include "primitives/primitives.hpp"
#include "ocp/test/allocation_counter.hpp"

namespace mpcb::primitives {
namespace {

TEST(Allocation, CurvatureUpdateAndEvaluationAllocateNothing) {
  const Config cfg;
  ocp::Problem prob(make_dbm(cfg) + make_lc(cfg, 3.5, "pv/1") + make_acc(cfg, 2) + make_pv(cfg, 1) +
                        make_pv(cfg, 2) + make_cv(cfg, 3) + make_ped(cfg, 4),
                    input_space(), cfg.horizon);
  const CurvatureSlots slots = curvature_slots(prob);
  const CurvatureProfile profile{{0.0, 30.0, 38.0}, {0.0, -0.19, 0.0}};
  std::vector<double> z(static_cast<std::size_t>(prob.nz()), 0.5), f(static_cast<std::size_t>(prob.nx())),
      grad(z.size()), g(static_cast<std::size_t>(prob.ng())),
      jac(static_cast<std::size_t>(prob.ng() * prob.nz())), lambda(f.size(), 1.0);

  const long before = mpcb::testing::allocations();
  for (int k = 0; k < 10; ++k) {
    set_curvature(prob, slots, profile, 5.0 * k);
    prob.dynamics(z.data(), f.data());
    prob.dynamics_vjp(z.data(), lambda.data(), grad.data());
    prob.stage_cost_gradient(z.data(), grad.data());
    prob.terminal_cost_gradient(z.data(), grad.data());
    prob.inequalities(z.data(), g.data());
    prob.inequality_jacobian(z.data(), jac.data());
  }
  EXPECT_EQ(mpcb::testing::allocations() - before, 0);
}

}  // namespace
}  // namespace mpcb::primitives

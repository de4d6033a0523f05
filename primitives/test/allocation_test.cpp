// The control loop's work on a composed problem of library primitives must not touch the heap:
// writing the curvature and evaluating f, J, g with their derivatives. Counts every operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "primitives/primitives.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC 12 reports malloc/free pairs in replacement operators as mismatched; they are matched here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace mpcb::primitives {
namespace {

TEST(Allocation, CurvatureUpdateAndEvaluationAllocateNothing) {
  const Config cfg;
  ocp::Problem prob(make_dbm(cfg) + make_lc(cfg, 3.5, "pv/1") + make_acc(cfg, 2) + make_pv(cfg, 1) +
                        make_pv(cfg, 2) + make_cv(cfg, 3) + make_ped(cfg, 4),
                    input_space(), cfg.horizon);
  const CurvatureSlots slots = curvature_slots(prob);
  const builder::CurvatureProfile profile{{0.0, 30.0, 38.0}, {0.0, -0.19, 0.0}};
  std::vector<double> z(static_cast<std::size_t>(prob.nz()), 0.5), f(static_cast<std::size_t>(prob.nx())),
      grad(z.size()), g(static_cast<std::size_t>(prob.ng())),
      jac(static_cast<std::size_t>(prob.ng() * prob.nz())), lambda(f.size(), 1.0);

  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) {
    set_curvature(prob, slots, profile, 5.0 * k);
    prob.dynamics(z.data(), f.data());
    prob.dynamics_vjp(z.data(), lambda.data(), grad.data());
    prob.stage_cost_gradient(z.data(), grad.data());
    prob.terminal_cost_gradient(z.data(), grad.data());
    prob.inequalities(z.data(), g.data());
    prob.inequality_jacobian(z.data(), jac.data());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace mpcb::primitives

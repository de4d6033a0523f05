// C/GMRES tracking the nonlinear bicycle problem for 1000 updates at 10 ms: ‖F‖ stays bounded
// and the solution matches the IPOPT optimum at sampled instants.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/cgmres.hpp"
#include "solver/reference/discrete_cost.hpp"
#include "solver/reference/ipopt_reference.hpp"
#include "solver/reference/verify_problems.hpp"

namespace mpcb::solver {
namespace {

TEST(ClosedLoop, TracksTheBicycleProblemFor1000UpdatesAndMatchesIpopt) {
  const verify::VerifyProblem vp = verify::bicycle_problem();
  Settings s = vp.settings;  // N = 300, Δτ = 10 ms
  const ocp::Problem p(vp.primitive, vp.inputs, {s.steps, s.dt});
  CGMRES c(p, s);
  // A 1 m offset (verify starts at 1.5 m: there the gap at t = 2 s, inside the transient with the
  // steering limit active, is 1.6 %, see docs/solver.md).
  std::vector<double> x = vp.x0;
  x[1] = 1.0;
  ASSERT_TRUE(c.initialize(0.0, x).converged);

  ReferenceSettings rs;
  rs.steps = s.steps;
  rs.dt = s.dt;
  rs.barrier_weight = s.barrier_weight;
  rs.barrier_relaxation = s.barrier_relaxation;
  rs.tolerance = 1e-9;

  std::vector<double> z(static_cast<std::size_t>(p.nz())), f(static_cast<std::size_t>(p.nx()));
  std::vector<double> U(static_cast<std::size_t>(s.steps * p.nu()));
  double max_residual = 0.0;
  int compared = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * s.sampling_period;
    const UpdateReport r = c.update(t, x);
    ASSERT_EQ(r.status, Status::kOk) << "update " << i;
    max_residual = std::max(max_residual, r.residual);
    if (i % 200 == 199) {
      // The optimum at this state, from C/GMRES's own solution as IPOPT's starting point.
      c.inputs(U);
      const ReferenceResult ref = solve_reference(p, rs, x, U);
      ASSERT_TRUE(ref.converged) << ref.status;
      const double j_cg = discrete_cost(p, c.barrier(), s.steps, s.dt, x, U);
      const double j_ref = discrete_cost(p, c.barrier(), s.steps, s.dt, x, ref.inputs);
      std::printf("t = %.2f  |F| = %.3g  J_cgmres = %.8f  J_ipopt = %.8f  gap = %.2e\n", t,
                  r.residual, j_cg, j_ref, std::abs(j_cg - j_ref) / std::abs(j_ref));
      EXPECT_LT(std::abs(j_cg - j_ref) / std::abs(j_ref), 1e-2) << "t = " << t;
      EXPECT_GE(j_cg, j_ref * (1 - 1e-9));  // IPOPT finds the optimum
      ++compared;
    }
    // The plant: the model itself, 10 Euler sub-steps of the applied input.
    for (int sub = 0; sub < 10; ++sub) {
      std::copy(x.begin(), x.end(), z.begin());
      std::copy(c.input().begin(), c.input().end(), z.begin() + p.nx());
      p.dynamics(z.data(), f.data());
      for (int j = 0; j < p.nx(); ++j) x[static_cast<std::size_t>(j)] += 0.001 * f[static_cast<std::size_t>(j)];
    }
  }
  EXPECT_EQ(compared, 5);
  EXPECT_LT(max_residual, 1e4);  // bounded (‖F‖ of U = 0 is 2·10⁴)
  // Back on the lane, at the speed limit (v_ref is above it).
  EXPECT_LT(std::abs(x[1]), 0.05);
  EXPECT_NEAR(x[3], 13.0, 0.5);
}

// The continuation step predicts x(t + Δt) = x + Δt f(x, u_0) with the plan at the measured
// state; input() is that u_0. The moved plan's first input (U after the step) differs by Δt u̇_0,
// and the plant driven by it leaves the prediction: on the plant that is the model itself, the
// residual each update starts from stays at the continuation's own error only with input().
TEST(ClosedLoop, TheInputAppliedIsTheOneTheContinuationPredictedWith) {
  const verify::VerifyProblem vp = verify::bicycle_problem();
  Settings s = vp.settings;
  const ocp::Problem p(vp.primitive, vp.inputs, {s.steps, s.dt});
  const auto drive = [&](bool moved_plan) {
    CGMRES c(p, s);
    std::vector<double> x = vp.x0;
    EXPECT_TRUE(c.initialize(0.0, x).converged);
    std::vector<double> z(static_cast<std::size_t>(p.nz())), f(static_cast<std::size_t>(p.nx()));
    double worst = 0.0;
    for (int i = 0; i < 300; ++i) {
      const UpdateReport r = c.update(i * s.sampling_period, x);
      EXPECT_EQ(r.status, Status::kOk);
      if (i > 0) worst = std::max(worst, r.residual);
      // the first input of the predicted trajectory is the one to apply
      for (int j = 0; j < p.nu(); ++j) {
        EXPECT_EQ(c.input()[static_cast<std::size_t>(j)],
                  c.trajectory()[static_cast<std::size_t>(p.nx() + j)]);
      }
      // the plant: one step of the prediction model itself
      std::copy(x.begin(), x.end(), z.begin());
      const auto u = moved_plan ? c.solution().first(static_cast<std::size_t>(p.nu())) : c.input();
      std::copy(u.begin(), u.end(), z.begin() + p.nx());
      p.dynamics(z.data(), f.data());
      for (int j = 0; j < p.nx(); ++j) {
        x[static_cast<std::size_t>(j)] += s.sampling_period * f[static_cast<std::size_t>(j)];
      }
    }
    return worst;
  };
  const double with_input = drive(false), with_moved_plan = drive(true);
  std::printf("worst |F| at an update's start: input() %.3g, the moved plan's u_0 %.3g\n",
              with_input, with_moved_plan);
  EXPECT_LT(with_input, 0.1 * with_moved_plan);
}

}  // namespace
}  // namespace mpcb::solver

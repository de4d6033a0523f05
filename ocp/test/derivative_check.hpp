#pragma once
/// The finite-difference check of every derivative a closed Problem offers, shared by the tests of
/// the ocp part and of the primitive library: at a point z, each of ∂f/∂z, f_zᵀλ (all, controlled
/// and uncontrolled blocks), ∇ℓ, ∇φ, ∂g/∂z, g_zᵀμ, ∇Σψ(g), ∂h/∂z and h_zᵀν against central
/// differences, relative error below `tolerance`.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "ocp/problem.hpp"

namespace mpcb::ocp::testing {

using Vec = std::vector<double>;

/// Central finite differences of a vector function v(z) of size m: returns m × n row-major.
inline Vec finite_jacobian(const std::function<void(const double*, double*)>& v, const Vec& z, int m) {
  const int n = static_cast<int>(z.size());
  Vec jac(static_cast<std::size_t>(m * n)), plus(static_cast<std::size_t>(m)), minus(plus.size());
  Vec zz = z;
  for (int c = 0; c < n; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    const double h = 1e-6 * std::max(1.0, std::abs(z[uc]));
    zz[uc] = z[uc] + h;
    v(zz.data(), plus.data());
    zz[uc] = z[uc] - h;
    v(zz.data(), minus.data());
    zz[uc] = z[uc];
    for (int r = 0; r < m; ++r) {
      const auto ur = static_cast<std::size_t>(r);
      jac[ur * static_cast<std::size_t>(n) + uc] = (plus[ur] - minus[ur]) / (2.0 * h);
    }
  }
  return jac;
}

inline void expect_close(const Vec& exact, const Vec& fd, const std::string& what, double tolerance) {
  ASSERT_EQ(exact.size(), fd.size()) << what;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double scale = std::max({1.0, std::abs(exact[i]), std::abs(fd[i])});
    EXPECT_LT(std::abs(exact[i] - fd[i]) / scale, tolerance)
        << what << " entry " << i << ": exact " << exact[i] << " vs fd " << fd[i];
  }
}

inline Vec transpose_times(const Vec& jac, int m, int n, const Vec& w) {
  Vec out(static_cast<std::size_t>(n), 0.0);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < n; ++c) {
      out[static_cast<std::size_t>(c)] +=
          jac[static_cast<std::size_t>(r * n + c)] * w[static_cast<std::size_t>(r)];
    }
  }
  return out;
}

/// A smooth penalty standing in for a solver's barrier (written not to overflow for large g:
/// log(1 + e^g) = max(g, 0) + log(1 + e^−|g|)).
struct SoftPlusPenalty {
  void operator()(double g, int row, double& psi, double& slope) const {
    const double w = 1.0 + 0.1 * row;
    psi = w * (std::max(g, 0.0) + std::log1p(std::exp(-std::abs(g))));
    slope = w / (1.0 + std::exp(-g));
  }
  void operator()(double g, int row, double& psi, double& slope, double& curvature) const {
    (*this)(g, row, psi, slope);
    const double e = std::exp(-std::abs(g));  // the logistic's slope is even in g; e^−|g| stays finite
    curvature = (1.0 + 0.1 * row) * e / ((1.0 + e) * (1.0 + e));
  }
};

/// The second derivatives of `prob` at z (controlled coordinates) against central differences
/// of its exact gradients: ∇²(ℓ + Σψ(g)) (stage_hessians), Σ λ_r ∇²f_r (dynamics_hessians),
/// ∇²φ, Σ ν_r ∇²h_r and ∂h/∂z (equality_hessian), and the dense controlled ∂f/∂z
/// (dynamics_packed_layout).
inline void expect_second_derivatives_match_finite_differences(const Problem& prob, const Vec& z,
                                                               std::mt19937& rng,
                                                               double tolerance = 1e-6) {
  const int nx = prob.nx(), nz = prob.nz(), nc = prob.nzc(), nh = prob.nh();
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const auto pos = prob.controlled_positions();
  std::vector<int> controlled;  // z index of each controlled position
  for (int i = 0; i < nz; ++i) {
    if (pos[static_cast<std::size_t>(i)] >= 0) controlled.push_back(i);
  }
  ASSERT_EQ(static_cast<int>(controlled.size()), nc);
  // The Jacobian of a gradient (nz entries, controlled ones meaningful) in controlled coordinates.
  const auto hessian_of = [&](const std::function<void(const double*, double*)>& gradient,
                              const Vec& at) {
    const Vec full = finite_jacobian(
        [&](const double* zz, double* out) {
          Vec g(static_cast<std::size_t>(nz), 0.0);
          gradient(zz, g.data());
          for (int i = 0; i < nc; ++i) out[i] = g[static_cast<std::size_t>(controlled[static_cast<std::size_t>(i)])];
        },
        at, nc);
    const int n = static_cast<int>(at.size());
    Vec h(static_cast<std::size_t>(nc * nc), 0.0);
    for (int i = 0; i < nc; ++i) {
      for (int j = 0; j < nc; ++j) {
        const int col = controlled[static_cast<std::size_t>(j)];
        if (col < n) h[static_cast<std::size_t>(i * nc + j)] = full[static_cast<std::size_t>(i * n + col)];
      }
    }
    return h;
  };

  const SoftPlusPenalty pen;
  Vec G(static_cast<std::size_t>(nz), 0.0), Q(static_cast<std::size_t>(nc * nc), 0.0);
  prob.stage_hessians(1, z.data(), nz, pen, G.data(), nz, Q.data(), nc * nc);
  Vec G1(static_cast<std::size_t>(nz), 0.0);
  prob.stage_gradients(1, z.data(), nz, pen, G1.data(), nz, Directions::kControlled);
  for (int i : controlled) {
    const auto ui = static_cast<std::size_t>(i);
    EXPECT_NEAR(G[ui], G1[ui], 1e-12 * std::max(1.0, std::abs(G1[ui]))) << "gradient " << i;
  }
  expect_close(Q,
               hessian_of([&](const double* zz, double* g) {
                 prob.stage_gradients(1, zz, nz, pen, g, nz, Directions::kControlled);
               }, z),
               "stage Hessian", tolerance);

  Vec lambda(static_cast<std::size_t>(nx));
  for (double& x : lambda) x = d(rng);
  Vec Qf(static_cast<std::size_t>(nc * nc), 0.0);
  prob.dynamics_hessians(1, z.data(), nz, lambda.data(), nx, Qf.data(), nc * nc);
  expect_close(Qf,
               hessian_of([&](const double* zz, double* g) {
                 prob.dynamics_vjp(zz, lambda.data(), g, Blocks::kControlled);
               }, z),
               "lambda' d2f", tolerance);

  Vec packed(static_cast<std::size_t>(prob.dynamics_packed_size(Blocks::kControlled))), f(static_cast<std::size_t>(nx));
  prob.dynamics_linearize(z.data(), f.data(), packed.data(), Blocks::kControlled);
  Vec A(static_cast<std::size_t>(prob.nxc() * nc), 0.0);
  std::vector<Problem::PackedEntry> layout;
  prob.dynamics_packed_layout(layout);
  for (const Problem::PackedEntry& e : layout) {
    ASSERT_GE(e.index, 0);
    ASSERT_LT(e.index, static_cast<int>(packed.size()));
    A[static_cast<std::size_t>(e.row * nc + e.col)] += packed[static_cast<std::size_t>(e.index)];
  }
  Vec jf(static_cast<std::size_t>(nx * nz));
  prob.dynamics_jacobian(z.data(), jf.data());
  for (int r = 0; r < prob.nxc(); ++r) {
    for (int c = 0; c < nc; ++c) {
      EXPECT_EQ(A[static_cast<std::size_t>(r * nc + c)],
                jf[static_cast<std::size_t>(controlled[static_cast<std::size_t>(r)] * nz + controlled[static_cast<std::size_t>(c)])])
          << "dense controlled df/dz " << r << "," << c;
    }
  }

  const Vec x(z.begin(), z.begin() + nx);
  Vec Qt(static_cast<std::size_t>(nc * nc), 0.0);
  prob.terminal_cost_hessian(x.data(), Qt.data());
  expect_close(Qt, hessian_of([&](const double* xx, double* g) { prob.terminal_cost_gradient(xx, g); }, x),
               "terminal Hessian", tolerance);

  if (nh > 0) {
    Vec nu(static_cast<std::size_t>(nh));
    for (double& v : nu) v = d(rng);
    Vec Qh(static_cast<std::size_t>(nc * nc), 0.0), jh(static_cast<std::size_t>(nh * nc));
    prob.equality_hessian(z.data(), nu.data(), Qh.data(), jh.data());
    expect_close(Qh, hessian_of([&](const double* zz, double* g) { prob.equality_vjp(zz, nu.data(), g); }, z),
                 "nu' d2h", tolerance);
    Vec full(static_cast<std::size_t>(nh * nz));
    prob.equality_jacobian(z.data(), full.data());
    for (int r = 0; r < nh; ++r) {
      for (int c = 0; c < nc; ++c) {
        EXPECT_EQ(jh[static_cast<std::size_t>(r * nc + c)],
                  full[static_cast<std::size_t>(r * nz + controlled[static_cast<std::size_t>(c)])]);
      }
    }
  }
}

/// Every derivative of `prob` at z against central finite differences; λ, μ, ν drawn from rng.
inline void expect_derivatives_match_finite_differences(const Problem& prob, const Vec& z,
                                                        std::mt19937& rng, double tolerance = 1e-6) {
  const int nx = prob.nx(), nz = prob.nz(), ng = prob.ng(), nh = prob.nh();
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const auto random_vector = [&](int n) {
    Vec v(static_cast<std::size_t>(n));
    for (double& x : v) x = d(rng);
    return v;
  };

  Vec jf(static_cast<std::size_t>(nx * nz));
  prob.dynamics_jacobian(z.data(), jf.data());
  expect_close(jf, finite_jacobian([&](const double* zz, double* f) { prob.dynamics(zz, f); }, z, nx),
               "df/dz", tolerance);
  const Vec lambda = random_vector(nx);
  Vec vjp(static_cast<std::size_t>(nz), 0.0);
  prob.dynamics_vjp(z.data(), lambda.data(), vjp.data());
  expect_close(vjp, transpose_times(jf, nx, nz, lambda), "f_z' lambda", tolerance);
  Vec split(static_cast<std::size_t>(nz), 0.0);  // controlled + uncontrolled = all
  prob.dynamics_vjp(z.data(), lambda.data(), split.data(), Blocks::kControlled);
  prob.dynamics_vjp(z.data(), lambda.data(), split.data(), Blocks::kUncontrolled);
  expect_close(split, vjp, "controlled + uncontrolled", tolerance);

  Vec gl(static_cast<std::size_t>(nz), 0.0);
  prob.stage_cost_gradient(z.data(), gl.data());
  expect_close(gl, finite_jacobian([&](const double* zz, double* c) { c[0] = prob.stage_cost(zz); }, z, 1),
               "dl/dz", tolerance);
  const Vec x(z.begin(), z.begin() + nx);
  Vec gt(static_cast<std::size_t>(nx), 0.0);
  prob.terminal_cost_gradient(x.data(), gt.data());
  expect_close(gt, finite_jacobian([&](const double* xx, double* c) { c[0] = prob.terminal_cost(xx); }, x, 1),
               "dphi/dx", tolerance);

  if (ng > 0) {
    Vec jg(static_cast<std::size_t>(ng * nz));
    prob.inequality_jacobian(z.data(), jg.data());
    expect_close(jg, finite_jacobian([&](const double* zz, double* g) { prob.inequalities(zz, g); }, z, ng),
                 "dg/dz", tolerance);
    const Vec mu = random_vector(ng);
    Vec gvjp(static_cast<std::size_t>(nz), 0.0);
    prob.inequality_vjp(z.data(), mu.data(), gvjp.data());
    expect_close(gvjp, transpose_times(jg, ng, nz, mu), "g_z' mu", tolerance);
    Vec gpen(static_cast<std::size_t>(nz), 0.0);
    const SoftPlusPenalty pen;
    prob.penalized_inequalities(z.data(), pen, gpen.data());
    Vec scratch(static_cast<std::size_t>(nz));
    expect_close(gpen,
                 finite_jacobian(
                     [&](const double* zz, double* c) { c[0] = prob.penalized_inequalities(zz, pen, scratch.data()); },
                     z, 1),
                 "d(sum psi(g))/dz", tolerance);
  }
  if (nh > 0) {
    Vec jh(static_cast<std::size_t>(nh * nz));
    prob.equality_jacobian(z.data(), jh.data());
    expect_close(jh, finite_jacobian([&](const double* zz, double* h) { prob.equalities(zz, h); }, z, nh),
                 "dh/dz", tolerance);
    const Vec nu = random_vector(nh);
    Vec hvjp(static_cast<std::size_t>(nz), 0.0);
    prob.equality_vjp(z.data(), nu.data(), hvjp.data());
    expect_close(hvjp, transpose_times(jh, nh, nz, nu), "h_z' nu", tolerance);
  }
}

}  // namespace mpcb::ocp::testing

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "ocp/test/test_primitives.hpp"

namespace mpcb::ocp {
namespace {

using testing::agent;
using testing::coupling;
using testing::speed;
using testing::tracker;
using testing::two_inputs;
using testing::vehicle;

using Vec = std::vector<double>;

/// Central finite differences of a vector function v(z) of size m: returns m × n row-major.
Vec finite_jacobian(const std::function<void(const double*, double*)>& v, const Vec& z, int m) {
  const int n = static_cast<int>(z.size());
  Vec jac(static_cast<std::size_t>(m * n)), plus(static_cast<std::size_t>(m)), minus(plus.size());
  Vec zz = z;
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(z[static_cast<std::size_t>(c)]));
    zz[static_cast<std::size_t>(c)] = z[static_cast<std::size_t>(c)] + h;
    v(zz.data(), plus.data());
    zz[static_cast<std::size_t>(c)] = z[static_cast<std::size_t>(c)] - h;
    v(zz.data(), minus.data());
    zz[static_cast<std::size_t>(c)] = z[static_cast<std::size_t>(c)];
    for (int r = 0; r < m; ++r) {
      jac[static_cast<std::size_t>(r * n + c)] =
          (plus[static_cast<std::size_t>(r)] - minus[static_cast<std::size_t>(r)]) / (2.0 * h);
    }
  }
  return jac;
}

void expect_close(const Vec& exact, const Vec& fd, const std::string& what) {
  ASSERT_EQ(exact.size(), fd.size()) << what;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double scale = std::max({1.0, std::abs(exact[i]), std::abs(fd[i])});
    EXPECT_LT(std::abs(exact[i] - fd[i]) / scale, 1e-6)
        << what << " entry " << i << ": exact " << exact[i] << " vs fd " << fd[i];
  }
}

Vec transpose_times(const Vec& jac, int m, int n, const Vec& w) {
  Vec out(static_cast<std::size_t>(n), 0.0);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < n; ++c) {
      out[static_cast<std::size_t>(c)] += jac[static_cast<std::size_t>(r * n + c)] * w[static_cast<std::size_t>(r)];
    }
  }
  return out;
}

/// A smooth penalty standing in for a solver's barrier.
struct SoftPlusPenalty {
  void operator()(double g, int row, double& psi, double& slope) const {
    const double w = 1.0 + 0.1 * row;
    psi = w * std::log1p(std::exp(g));
    slope = w / (1.0 + std::exp(-g));
  }
};

struct Case {
  std::string name;
  std::function<Primitive()> make;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Derivatives : public ::testing::TestWithParam<Case> {};

TEST_P(Derivatives, MatchCentralFiniteDifferences) {
  const Problem prob(GetParam().make(), two_inputs(), {});
  const int nx = prob.nx(), nz = prob.nz(), ng = prob.ng(), nh = prob.nh();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Vec z(static_cast<std::size_t>(nz));
    for (double& v : z) v = d(rng);
    z[static_cast<std::size_t>(prob.index_of("car.v"))] += 5.0;  // keep away from v = 0

    // f and its products
    Vec jf(static_cast<std::size_t>(nx * nz));
    prob.dynamics_jacobian(z.data(), jf.data());
    expect_close(jf, finite_jacobian([&](const double* zz, double* f) { prob.dynamics(zz, f); }, z, nx),
                 "df/dz");
    Vec lambda(static_cast<std::size_t>(nx));
    for (double& v : lambda) v = d(rng);
    Vec vjp(static_cast<std::size_t>(nz), 0.0);
    prob.dynamics_vjp(z.data(), lambda.data(), vjp.data());
    expect_close(vjp, transpose_times(jf, nx, nz, lambda), "f_z' lambda");
    // Controlled + uncontrolled products add up to the full product.
    Vec split(static_cast<std::size_t>(nz), 0.0);
    prob.dynamics_vjp(z.data(), lambda.data(), split.data(), Blocks::kControlled);
    prob.dynamics_vjp(z.data(), lambda.data(), split.data(), Blocks::kUncontrolled);
    expect_close(split, vjp, "controlled + uncontrolled");
    // A packed linearisation reproduces f and the product without evaluating terms again.
    for (Blocks which : {Blocks::kAll, Blocks::kControlled, Blocks::kUncontrolled}) {
      Vec packed(static_cast<std::size_t>(prob.dynamics_packed_size(which)));
      Vec f_lin(static_cast<std::size_t>(nx), 0.0), f_ref(static_cast<std::size_t>(nx), 0.0);
      prob.dynamics_linearize(z.data(), f_lin.data(), packed.data(), which);
      prob.dynamics(z.data(), f_ref.data(), which);
      expect_close(f_lin, f_ref, "linearised f");
      Vec packed_vjp(static_cast<std::size_t>(nz), 0.0), direct(static_cast<std::size_t>(nz), 0.0);
      prob.dynamics_packed_vjp(packed.data(), lambda.data(), packed_vjp.data(), which);
      prob.dynamics_vjp(z.data(), lambda.data(), direct.data(), which);
      expect_close(packed_vjp, direct, "packed f_z' lambda");
    }

    // costs
    Vec gl(static_cast<std::size_t>(nz), 0.0);
    prob.stage_cost_gradient(z.data(), gl.data());
    expect_close(gl, finite_jacobian([&](const double* zz, double* c) { c[0] = prob.stage_cost(zz); }, z, 1),
                 "dl/dz");
    Vec x(z.begin(), z.begin() + nx);
    Vec gt(static_cast<std::size_t>(nx), 0.0);
    prob.terminal_cost_gradient(x.data(), gt.data());
    expect_close(gt, finite_jacobian([&](const double* xx, double* c) { c[0] = prob.terminal_cost(xx); }, x, 1),
                 "dphi/dx");

    // inequalities
    if (ng > 0) {
      Vec jg(static_cast<std::size_t>(ng * nz));
      prob.inequality_jacobian(z.data(), jg.data());
      expect_close(jg, finite_jacobian([&](const double* zz, double* g) { prob.inequalities(zz, g); }, z, ng),
                   "dg/dz");
      Vec mu(static_cast<std::size_t>(ng));
      for (double& v : mu) v = d(rng);
      Vec gvjp(static_cast<std::size_t>(nz), 0.0);
      prob.inequality_vjp(z.data(), mu.data(), gvjp.data());
      expect_close(gvjp, transpose_times(jg, ng, nz, mu), "g_z' mu");
      Vec gpen(static_cast<std::size_t>(nz), 0.0);
      const SoftPlusPenalty pen;
      prob.penalized_inequalities(z.data(), pen, gpen.data());
      Vec scratch(static_cast<std::size_t>(nz));
      expect_close(gpen,
                   finite_jacobian(
                       [&](const double* zz, double* c) {
                         c[0] = prob.penalized_inequalities(zz, pen, scratch.data());
                       },
                       z, 1),
                   "d(sum psi(g))/dz");
    }
    // equalities
    if (nh > 0) {
      Vec jh(static_cast<std::size_t>(nh * nz));
      prob.equality_jacobian(z.data(), jh.data());
      expect_close(jh, finite_jacobian([&](const double* zz, double* h) { prob.equalities(zz, h); }, z, nh),
                   "dh/dz");
      Vec nu(static_cast<std::size_t>(nh));
      for (double& v : nu) v = d(rng);
      Vec hvjp(static_cast<std::size_t>(nz), 0.0);
      prob.equality_vjp(z.data(), nu.data(), hvjp.data());
      expect_close(hvjp, transpose_times(jh, nh, nz, nu), "h_z' nu");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    TestPrimitives, Derivatives,
    ::testing::Values(Case{"vehicle", [] { return vehicle(); }},
                      Case{"tracking", [] { return vehicle() + tracker() + speed(); }},
                      Case{"agents", [] { return vehicle() + agent(1) + agent(2) + agent(3); }},
                      Case{"everything",
                           [] { return vehicle() + tracker() + speed() + agent(7) + coupling(); }}),
    [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

TEST(Dual, ElementaryFunctionsHaveExactDerivatives) {
  using D = Dual<2>;
  const D x = D::variable(0.7, 0), y = D::variable(-1.3, 1);
  const auto check = [](const D& r, double v, double dx, double dy) {
    EXPECT_NEAR(r.v, v, 1e-14);
    EXPECT_NEAR(r.d[0], dx, 1e-12);
    EXPECT_NEAR(r.d[1], dy, 1e-12);
  };
  check(x * y, 0.7 * -1.3, -1.3, 0.7);
  check(x / y, 0.7 / -1.3, 1.0 / -1.3, -0.7 / (1.3 * 1.3));
  check(sin(x), std::sin(0.7), std::cos(0.7), 0.0);
  check(cos(y), std::cos(-1.3), 0.0, -std::sin(-1.3));
  check(sqrt(x), std::sqrt(0.7), 0.5 / std::sqrt(0.7), 0.0);
  check(exp(y), std::exp(-1.3), 0.0, std::exp(-1.3));
  check(log(x), std::log(0.7), 1.0 / 0.7, 0.0);
  check(atan2(y, x), std::atan2(-1.3, 0.7), 1.3 / (0.49 + 1.69), 0.7 / (0.49 + 1.69));
  check(2.0 - x, 1.3, -1.0, 0.0);
  check(1.0 / y, 1.0 / -1.3, 0.0, -1.0 / (1.3 * 1.3));
  check(tan(x), std::tan(0.7), 1.0 + std::tan(0.7) * std::tan(0.7), 0.0);
}

}  // namespace
}  // namespace mpcb::ocp

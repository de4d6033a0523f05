// Every primitive's AD derivatives against central finite differences (the check of
// ocp/test/derivative_test.cpp), over all primitives, both ego models and a curved reference line
// whose curvature steps fall inside the sampled range of s.
#include <functional>
#include <random>

#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Stage;
using testing::Vec;

Vec finite_jacobian(const std::function<void(const double*, double*)>& fn, const Vec& z, int m) {
  const int n = static_cast<int>(z.size());
  Vec jac(static_cast<std::size_t>(m * n)), plus(static_cast<std::size_t>(m)), minus(plus.size());
  Vec zz = z;
  for (int c = 0; c < n; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    const double h = 1e-6 * std::max(1.0, std::abs(z[uc]));
    zz[uc] = z[uc] + h;
    fn(zz.data(), plus.data());
    zz[uc] = z[uc] - h;
    fn(zz.data(), minus.data());
    zz[uc] = z[uc];
    for (int r = 0; r < m; ++r) {
      const auto ur = static_cast<std::size_t>(r);
      jac[ur * static_cast<std::size_t>(n) + uc] = (plus[ur] - minus[ur]) / (2.0 * h);
    }
  }
  return jac;
}

void expect_close(const Vec& exact, const Vec& fd, const std::string& what) {
  ASSERT_EQ(exact.size(), fd.size()) << what;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double scale = std::max({1.0, std::abs(exact[i]), std::abs(fd[i])});
    EXPECT_LT(std::abs(exact[i] - fd[i]) / scale, 2e-6)
        << what << " entry " << i << ": exact " << exact[i] << " vs fd " << fd[i];
  }
}

struct Case {
  std::string name;
  std::function<ocp::Primitive(const Config&)> make;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Derivatives : public ::testing::TestWithParam<Case> {};

TEST_P(Derivatives, MatchCentralFiniteDifferences) {
  const Config cfg;
  Stage s(GetParam().make(cfg), cfg);
  // A curved line: steps at s = 15, 25, 32 (inside the sampled x range).
  const builder::CurvatureProfile profile{{0.0, 15.0, 25.0, 32.0}, {0.0, 0.08, -0.05, 0.02}};
  set_curvature(s.problem, curvature_slots(s.problem), profile);
  const ocp::Problem& prob = s.problem;
  const int nx = prob.nx(), nz = prob.nz(), ng = prob.ng();
  std::mt19937 rng(7);
  const auto in = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 6; ++trial) {
    for (double& v : s.z) v = in(-1.0, 1.0);
    s.ego(ego::kX) = in(10.0, 35.0);
    s.ego(ego::kV) = trial == 0 ? 0.3 : in(0.5, 15.0);  // includes the low-speed floor of DBM
    for (const auto& b : prob.blocks()) {
      if (b.name == "ego") continue;
      s.at(b.name + ".x") = s.ego(ego::kX) + in(-8.0, 8.0);
      s.at(b.name + ".y") = in(-3.0, 3.0);
    }
    const Vec& z = s.z;

    Vec jf(static_cast<std::size_t>(nx * nz));
    prob.dynamics_jacobian(z.data(), jf.data());
    expect_close(jf, finite_jacobian([&](const double* zz, double* f) { prob.dynamics(zz, f); }, z, nx),
                 "df/dz");

    Vec gl(static_cast<std::size_t>(nz), 0.0);
    prob.stage_cost_gradient(z.data(), gl.data());
    expect_close(gl, finite_jacobian([&](const double* zz, double* c) { c[0] = prob.stage_cost(zz); }, z, 1),
                 "dl/dz");

    const Vec x(z.begin(), z.begin() + nx);
    Vec gt(static_cast<std::size_t>(nx), 0.0);
    prob.terminal_cost_gradient(x.data(), gt.data());
    expect_close(gt, finite_jacobian([&](const double* xx, double* c) { c[0] = prob.terminal_cost(xx); }, x, 1),
                 "dphi/dx");

    if (ng > 0) {
      Vec jg(static_cast<std::size_t>(ng * nz));
      prob.inequality_jacobian(z.data(), jg.data());
      expect_close(jg, finite_jacobian([&](const double* zz, double* g) { prob.inequalities(zz, g); }, z, ng),
                   "dg/dz");
    }
  }
}

ocp::Primitive with_kbm(const Config& c, ocp::Primitive p) { return make_kbm(c) + p; }

INSTANTIATE_TEST_SUITE_P(
    AllPrimitives, Derivatives,
    ::testing::Values(
        Case{"KBM", [](const Config& c) { return make_kbm(c); }},
        Case{"DBM", [](const Config& c) { return make_dbm(c); }},
        Case{"LK", [](const Config& c) { return with_kbm(c, make_lk(c, 0.5)); }},
        Case{"Avoid", [](const Config& c) { return with_kbm(c, make_avoid(c, 25.0, 0.3)); }},
        Case{"LC", [](const Config& c) { return with_kbm(c, make_lc(c, 3.5, "pv/1")) + make_pv(c, 1); }},
        Case{"CS", [](const Config& c) { return with_kbm(c, make_cs(c, 10.0)); }},
        Case{"ACC", [](const Config& c) { return with_kbm(c, make_acc(c, 2, 20.0)) + make_pv(c, 2); }},
        Case{"Stop", [](const Config& c) { return with_kbm(c, make_stop(c, 30.0)); }},
        Case{"PED", [](const Config& c) { return with_kbm(c, make_ped(c, 3)); }},
        Case{"PV", [](const Config& c) { return with_kbm(c, make_pv(c, 4)); }},
        Case{"CV", [](const Config& c) { return with_kbm(c, make_cv(c, 5)); }},
        Case{"DBM_everything",
             [](const Config& c) {
               return make_dbm(c) + make_lc(c, -3.5, "pv/1") + make_acc(c, 2) + make_pv(c, 1) +
                      make_pv(c, 2) + make_cv(c, 3) + make_ped(c, 4);
             }}),
    [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace mpcb::primitives

// Every primitive's AD derivatives against central finite differences (the check of
// ocp/test/derivative_test.cpp), over all primitives, both ego models and a curved reference line
// whose curvature steps fall inside the sampled range of s.
#include <functional>
#include <random>

#include "ocp/test/derivative_check.hpp"
#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Stage;
using testing::Vec;

struct Case {
  std::string name;
  std::function<ocp::Primitive(const Config&)> make;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Derivatives : public ::testing::TestWithParam<Case> {};

/// The terms' derivatives against central differences at random points with x in [x_lo, x_hi].
void expect_derivatives_match(const Case& c, const CurvatureProfile* profile, double x_lo, double x_hi) {
  const Config cfg;
  Stage s(c.make(cfg), cfg);
  if (profile != nullptr) set_curvature(s.problem, curvature_slots(s.problem), *profile);
  const ocp::Problem& prob = s.problem;
  std::mt19937 rng(7);
  const auto in = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 6; ++trial) {
    for (double& v : s.z) v = in(-1.0, 1.0);
    s.ego(ego::kX) = in(x_lo, x_hi);
    s.ego(ego::kV) = trial == 0 ? 0.3 : in(0.5, 15.0);  // includes the low-speed floor of DBM
    for (const auto& b : prob.blocks()) {
      if (b.name == "ego") continue;
      s.at(b.name + ".x") = s.ego(ego::kX) + in(-8.0, 8.0);
      s.at(b.name + ".y") = in(-3.0, 3.0);
    }
    ocp::testing::expect_derivatives_match_finite_differences(prob, s.z, rng, 2e-6);
    ocp::testing::expect_second_derivatives_match_finite_differences(prob, s.z, rng, 2e-5);
  }
}

TEST_P(Derivatives, MatchCentralFiniteDifferences) {
  // A curved line: steps at s = 15, 25, 32 (inside the sampled x range).
  const CurvatureProfile profile{{0.0, 15.0, 25.0, 32.0}, {0.0, 0.08, -0.05, 0.02}};
  expect_derivatives_match(GetParam(), &profile, 10.0, 35.0);
}

// Where the profile is flat (a constant arc, its steps far away) and on a straight line, the terms
// take κ as a number (detail::with_curvature) and skip what κ = 0 cancels: their own code paths.
TEST_P(Derivatives, MatchCentralFiniteDifferencesOnAConstantArc) {
  const CurvatureProfile profile{{0.0, 200.0}, {0.03, 0.0}};
  expect_derivatives_match(GetParam(), &profile, 10.0, 35.0);
}
TEST_P(Derivatives, MatchCentralFiniteDifferencesOnAStraightLine) {
  expect_derivatives_match(GetParam(), nullptr, 10.0, 35.0);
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

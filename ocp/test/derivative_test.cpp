#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "ocp/test/derivative_check.hpp"
#include "ocp/test/test_primitives.hpp"

namespace mpcb::ocp {
namespace {

using testing::agent;
using testing::coupling;
using testing::speed;
using testing::tracker;
using testing::two_inputs;
using testing::vehicle;

using testing::Vec;

struct Case {
  std::string name;
  std::function<Primitive()> make;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Derivatives : public ::testing::TestWithParam<Case> {};

TEST_P(Derivatives, MatchCentralFiniteDifferences) {
  const Problem prob(GetParam().make(), two_inputs(), {});
  const int nx = prob.nx(), nz = prob.nz();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Vec z(static_cast<std::size_t>(nz));
    for (double& v : z) v = d(rng);
    z[static_cast<std::size_t>(prob.index_of("car.v"))] += 5.0;  // keep away from v = 0
    testing::expect_derivatives_match_finite_differences(prob, z, rng);
    testing::expect_second_derivatives_match_finite_differences(prob, z, rng);

    Vec lambda(static_cast<std::size_t>(nx));
    for (double& v : lambda) v = d(rng);
    // A packed linearisation reproduces f and the product without evaluating terms again.
    for (Blocks which : {Blocks::kAll, Blocks::kControlled, Blocks::kUncontrolled}) {
      Vec packed(static_cast<std::size_t>(prob.dynamics_packed_size(which)));
      Vec f_lin(static_cast<std::size_t>(nx), 0.0), f_ref(static_cast<std::size_t>(nx), 0.0);
      prob.dynamics_linearize(z.data(), f_lin.data(), packed.data(), which);
      prob.dynamics(z.data(), f_ref.data(), which);
      testing::expect_close(f_lin, f_ref, "linearised f", 1e-12);
      Vec packed_vjp(static_cast<std::size_t>(nz), 0.0), direct(static_cast<std::size_t>(nz), 0.0);
      prob.dynamics_packed_vjp(packed.data(), lambda.data(), packed_vjp.data(), which);
      prob.dynamics_vjp(z.data(), lambda.data(), direct.data(), which);
      testing::expect_close(packed_vjp, direct, "packed f_z' lambda", 1e-12);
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

TEST(LaneDual, ElementaryFunctionsHaveExactDerivatives) {
  // Lane 0 at (0.7, −1.3); lane 1 elsewhere, so that a lane mix-up shows.
  using D = DualLanes<2, 2>;
  D x(0.0), y(0.0);
  x.x[0][0] = 0.7, x.x[0][1] = 0.2, x.x[1][0] = x.x[1][1] = 1.0;
  y.x[0][0] = -1.3, y.x[0][1] = 0.9, y.x[2][0] = y.x[2][1] = 1.0;
  const auto check = [](const D& r, double v, double dx, double dy) {
    EXPECT_NEAR(r.x[0][0], v, 1e-14);
    EXPECT_NEAR(r.x[1][0], dx, 1e-12);
    EXPECT_NEAR(r.x[2][0], dy, 1e-12);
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
  check(square(y), 1.69, 0.0, -2.6);
}

}  // namespace
}  // namespace mpcb::ocp

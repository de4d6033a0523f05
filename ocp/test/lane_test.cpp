// The batched evaluations on SIMD lanes (ocp/lane_dual.hpp): a point's result must not depend on
// which points shared its lanes, also when the term branches on a value and the lanes disagree.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ocp/function.hpp"

namespace mpcb::ocp {
namespace {

using Vec = std::vector<double>;

/// Two outputs; the first takes one branch or the other on the sign of a[0] (a kink-free
/// switch, so that both branches are smooth where they are used).
const auto kBranching = [](const auto* a, const double* p, auto* y) {
  if (value(a[0]) > 0.0) {
    y[0] = a[0] * sin(a[1]) + p[0] * square(a[2]);
  } else {
    y[0] = exp(a[0]) * cos(a[1]) / (1.0 + square(a[2]));
  }
  y[1] = sqrt(1.0 + square(a[0] - a[2])) * atan(a[1]) - 2.0 / (3.0 + a[1] * a[1]);
};

/// n points, the first coordinate alternating in sign so that every lane block sees both
/// branches, or one sign only.
Vec points(int n, bool mixed) {
  Vec a(static_cast<std::size_t>(3 * n));
  for (int k = 0; k < n; ++k) {
    const double sign = mixed && k % 3 == 1 ? -1.0 : 1.0;
    a[static_cast<std::size_t>(3 * k)] = sign * (0.3 + 0.01 * k);
    a[static_cast<std::size_t>(3 * k + 1)] = 0.7 - 0.02 * k;
    a[static_cast<std::size_t>(3 * k + 2)] = -0.4 + 0.015 * k;
  }
  return a;
}

class Lanes : public ::testing::TestWithParam<bool> {};

TEST_P(Lanes, FirstOrderDoesNotDependOnTheOtherPointsInTheBlock) {
  const auto f = make_function<3, 2>(kBranching);
  const double p = 0.8;
  const int n = 19;  // two whole lane blocks and a partial one
  const Vec a = points(n, GetParam());
  const int seeds[3] = {0, 1, 2};
  Vec y(2 * n), jac(2 * 3 * n);
  f->jacobian_batch(n, a.data(), &p, 3, seeds, y.data(), jac.data());
  for (int k = 0; k < n; ++k) {
    double y1[2], j1[6];
    f->jacobian_batch(1, a.data() + 3 * k, &p, 3, seeds, y1, j1);  // alone in the lanes
    for (int r = 0; r < 2; ++r) {
      EXPECT_EQ(y[static_cast<std::size_t>(2 * k + r)], y1[r]) << "point " << k << " row " << r;
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(jac[static_cast<std::size_t>(6 * k + 3 * r + c)], j1[3 * r + c])
            << "point " << k << " row " << r << " column " << c;
      }
    }
  }
}

TEST_P(Lanes, SecondOrderDoesNotDependOnTheOtherPointsInTheBlock) {
  const auto f = make_function<3, 2>(kBranching);
  const double p = 0.8;
  const int n = 19;
  const Vec a = points(n, GetParam());
  const int seeds[2] = {0, 2};  // two of three directions: T = 3 entries per output
  Vec y(2 * n), jac(2 * 2 * n), hess(2 * 3 * n);
  f->hessian_batch(n, a.data(), &p, 2, seeds, y.data(), jac.data(), hess.data());
  for (int k = 0; k < n; ++k) {
    double y1[2], j1[4], h1[6];
    f->hessian_batch(1, a.data() + 3 * k, &p, 2, seeds, y1, j1, h1);
    for (int r = 0; r < 2; ++r) {
      EXPECT_EQ(y[static_cast<std::size_t>(2 * k + r)], y1[r]) << "point " << k;
      for (int c = 0; c < 2; ++c) EXPECT_EQ(jac[static_cast<std::size_t>(4 * k + 2 * r + c)], j1[2 * r + c]);
      for (int t = 0; t < 3; ++t) EXPECT_EQ(hess[static_cast<std::size_t>(6 * k + 3 * r + t)], h1[3 * r + t]);
    }
  }
}

TEST_P(Lanes, SecondOrderMatchesDifferencesOfTheExactGradient) {
  const auto f = make_function<3, 2>(kBranching);
  const double p = 0.8;
  const int n = 11;
  const Vec a = points(n, GetParam());
  const int seeds[3] = {0, 1, 2};
  Vec y(2 * n), jac(2 * 3 * n), hess(2 * 6 * n);
  f->hessian_batch(n, a.data(), &p, 3, seeds, y.data(), jac.data(), hess.data());
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    for (int s = 0; s < 3; ++s) {
      double ap[3], am[3], yp[2], ym[2], jp[6], jm[6];
      for (int i = 0; i < 3; ++i) ap[i] = am[i] = a[static_cast<std::size_t>(3 * k + i)];
      ap[s] += h;
      am[s] -= h;
      f->jacobian(ap, &p, yp, jp);
      f->jacobian(am, &p, ym, jm);
      for (int r = 0; r < 2; ++r) {
        for (int t = s; t < 3; ++t) {
          const double fd = (jp[3 * r + t] - jm[3 * r + t]) / (2.0 * h);
          const int idx = s * 3 - s * (s - 1) / 2 + (t - s);  // packed upper triangle (s ≤ t)
          EXPECT_NEAR(hess[static_cast<std::size_t>(12 * k + 6 * r + idx)], fd, 1e-7)
              << "point " << k << " row " << r << " d2/da" << s << "da" << t;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BranchesAgreeOrNot, Lanes, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("Mixed") : std::string("Uniform");
                         });

TEST(LaneCondition, ReportsDisagreeingLanes) {
  detail::lanes_diverged = false;
  LaneValues<4> v{{1.0, 2.0, 3.0, 4.0}};
  EXPECT_TRUE(static_cast<bool>(v > 0.0));
  EXPECT_FALSE(detail::lanes_diverged);
  EXPECT_FALSE(static_cast<bool>(v > 5.0));
  EXPECT_FALSE(detail::lanes_diverged);
  (void)static_cast<bool>(v > 2.5);
  EXPECT_TRUE(detail::lanes_diverged);
  detail::lanes_diverged = false;
}

}  // namespace
}  // namespace mpcb::ocp

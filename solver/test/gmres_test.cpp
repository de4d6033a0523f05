#include "solver/gmres.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace mpcb::solver {
namespace {

Eigen::MatrixXd well_conditioned(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = d(rng);
  A += 2.0 * n * Eigen::MatrixXd::Identity(n, n) / 3.0;
  return A;
}

TEST(Gmres, FullKrylovSpaceMatchesDenseSolve) {
  const int n = 20;
  const Eigen::MatrixXd A = well_conditioned(n, 1);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Gmres g(n, n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  auto apply = [&](const double* v, double* av) {
    Eigen::Map<Eigen::VectorXd>(av, n) = A * Eigen::Map<const Eigen::VectorXd>(v, n);
  };
  const GmresResult r = g.solve(n, n, apply, b.data(), x.data());
  const Eigen::VectorXd exact = A.partialPivLu().solve(b);
  EXPECT_LT((x - exact).norm(), 1e-10 * exact.norm());
  EXPECT_LE(r.iterations, n);
  EXPECT_LT(r.residual, 1e-10 * r.initial_residual);
}

TEST(Gmres, WarmStartSolvesForTheCorrection) {
  const int n = 12;
  const Eigen::MatrixXd A = well_conditioned(n, 2);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd exact = A.partialPivLu().solve(b);
  Eigen::VectorXd x = exact + 1e-3 * Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);  // a warm start
  const Eigen::VectorXd r0 = b - A * x;
  Gmres g(n, n);
  auto apply = [&](const double* v, double* av) {
    Eigen::Map<Eigen::VectorXd>(av, n) = A * Eigen::Map<const Eigen::VectorXd>(v, n);
  };
  g.solve(n, n, apply, r0.data(), x.data());
  EXPECT_LT((x - exact).norm(), 1e-12);
}

TEST(Gmres, FewIterationsReduceTheResidualMonotonically) {
  const int n = 40;
  const Eigen::MatrixXd A = well_conditioned(n, 3);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  auto apply = [&](const double* v, double* av) {
    Eigen::Map<Eigen::VectorXd>(av, n) = A * Eigen::Map<const Eigen::VectorXd>(v, n);
  };
  Gmres g(n, 10);
  double previous = b.norm();
  for (int k = 1; k <= 10; ++k) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const GmresResult r = g.solve(n, k, apply, b.data(), x.data());
    EXPECT_EQ(r.iterations, k);
    EXPECT_NEAR(r.residual, (b - A * x).norm(), 1e-9);  // the Givens estimate is the residual
    EXPECT_LE(r.residual, previous + 1e-12);
    previous = r.residual;
  }
}

TEST(Gmres, ZeroRightHandSideAndEmptySystemAreGuarded) {
  Gmres g(4, 4);
  int calls = 0;
  auto apply = [&](const double*, double* av) {
    ++calls;
    for (int i = 0; i < 4; ++i) av[i] = 0.0;
  };
  const double zero[4] = {0, 0, 0, 0};
  double x[4] = {1, 2, 3, 4};
  const GmresResult r = g.solve(4, 4, apply, zero, x);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(x[2], 3.0);  // untouched: the correction is zero
  EXPECT_EQ(g.solve(0, 4, apply, zero, x).iterations, 0);
  // A singular operator (A v = 0) stops without dividing by zero.
  const double b[4] = {1, 0, 0, 0};
  const GmresResult s = g.solve(4, 4, apply, b, x);
  EXPECT_EQ(s.iterations, 0);
  for (double v : x) EXPECT_TRUE(std::isfinite(v));
  double big[5] = {};
  const double b5[5] = {1, 0, 0, 0, 0};
  EXPECT_THROW(g.solve(5, 4, apply, b5, big), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::solver

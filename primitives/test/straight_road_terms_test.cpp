// The ego's lateral terms written out by hand on straight stretches
// (primitives/detail/straight_road_terms.hpp) against the same terms under forward AD: equal to
// rounding where the road is straight, and the AD's own numbers where it is not (a curve starts
// inside the batch; a constant nonzero κ beyond it).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "primitives/curvature_profile.hpp"
#include "primitives/detail/straight_road_terms.hpp"
#include "primitives/primitives.hpp"
#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Vec;

/// A primitive's parameters with a reference line straight up to s = 40 m and κ = 0.02 1/m after.
Vec curved_parameters(const ocp::PrimitiveDefinition& def) {
  Vec p = def.parameter_defaults;
  for (std::size_t i = 0; i < def.parameter_names.size(); ++i) {
    if (def.parameter_names[i] == "kappa_width") write_curvature(p.data() + i, CurvatureProfile{{0.0, 40.0}, {0.0, 0.02}});
  }
  return p;
}

/// n points of K arguments: the first block at s in [0, 20] (straight), then s in [30, 70]
/// (across the step), then s in [80, 100] (on the curve); the other arguments random.
Vec points(int n, int K, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec a(static_cast<std::size_t>(n * K));
  for (int k = 0; k < n; ++k) {
    double* ak = a.data() + k * K;
    for (int i = 0; i < K; ++i) ak[i] = u(rng);
    ak[0] = k < 8 ? 10.0 + 10.0 * u(rng) : (k < 16 ? 50.0 + 20.0 * u(rng) : 90.0 + 10.0 * u(rng));
    if (K == 6) ak[3] = 8.0 + 6.0 * u(rng);  // v of the rate rows
  }
  return a;
}

const detail::ForwardAdFunction& hand_written(const ocp::Function& f) {
  const auto* h = dynamic_cast<const detail::ForwardAdFunction*>(&f);
  if (h == nullptr) throw std::logic_error("the term is not written out by hand");
  return *h;
}

void expect_near(const Vec& got, const Vec& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], 1e-12 * (1.0 + std::abs(want[i]))) << what << " " << i;
  }
}

const ocp::Term& term(const std::vector<ocp::Term>& terms, const std::string& label) {
  for (const ocp::Term& t : terms) {
    if (t.label == label) return t;
  }
  throw std::logic_error("no term " + label);
}

constexpr int kPoints = 21;  // two whole lane blocks and a partial one

TEST(StraightRoadTerms, TheRateCostsSecondOrderEqualsForwardAD) {
  const ocp::Primitive lk = make_lk(Config{}, 0.5);
  const ocp::PrimitiveDefinition& def = *lk.members()[0];
  const ocp::Function& f = *term(def.stage_costs, "J_rate").function;
  const ocp::Function& ad = hand_written(f).forward_ad();
  const Vec p = curved_parameters(def);
  std::mt19937 rng(3);
  const int K = 6, T = 21;
  const Vec a = points(kPoints, K, rng);
  const int seeds[K] = {0, 1, 2, 3, 4, 5};
  Vec y(kPoints), jac(kPoints * K), hess(kPoints * T, -1.0);
  Vec y_ad = y, jac_ad = jac, hess_ad = hess;
  f.hessian_batch(kPoints, a.data(), p.data(), K, seeds, y.data(), jac.data(), hess.data());
  ad.hessian_batch(kPoints, a.data(), p.data(), K, seeds, y_ad.data(), jac_ad.data(), hess_ad.data());
  expect_near(y, y_ad, "value");
  expect_near(jac, jac_ad, "jacobian");
  expect_near(hess, hess_ad, "hessian");
  EXPECT_NE(hess[detail::packed_index(K, 2, 2)], 0.0);  // θθ of the first (straight) point
}

TEST(StraightRoadTerms, TheFrenetRowsJacobianAndWeightedHessianEqualForwardAD) {
  const ocp::Primitive kbm = make_kbm(Config{});
  const ocp::PrimitiveDefinition& def = *kbm.members()[0];
  const ocp::Function& f = *def.blocks.at(0).dynamics.at(0).function;
  const ocp::Function& ad = hand_written(f).forward_ad();
  const Vec p = curved_parameters(def);
  std::mt19937 rng(4);
  const int K = 6, M = 3, T = 21;
  const Vec a = points(kPoints, K, rng);
  const int seeds[K] = {0, 1, 2, 3, 4, 5};
  Vec y(kPoints * M), jac(kPoints * M * K, -1.0), y_ad = y, jac_ad = jac;
  f.jacobian_batch(kPoints, a.data(), p.data(), K, seeds, y.data(), jac.data());
  ad.jacobian_batch(kPoints, a.data(), p.data(), K, seeds, y_ad.data(), jac_ad.data());
  expect_near(y, y_ad, "value");
  expect_near(jac, jac_ad, "jacobian");
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const int stride = 5;  // weights of a wider costate
  Vec w(kPoints * stride);
  for (double& e : w) e = u(rng);
  Vec hess(kPoints * T, -1.0), hess_ad = hess;
  f.weighted_hessian_batch(kPoints, a.data(), p.data(), K, seeds, w.data(), stride, hess.data());
  ad.weighted_hessian_batch(kPoints, a.data(), p.data(), K, seeds, w.data(), stride, hess_ad.data());
  expect_near(hess, hess_ad, "weighted hessian");
}

TEST(StraightRoadTerms, TheFootprintBoundsPenaltySumsEqualForwardAD) {
  const ocp::Primitive lk = make_lk(Config{}, 0.5);
  const ocp::PrimitiveDefinition& def = *lk.members()[0];
  const ocp::Function& f = *term(def.inequalities, "bounds").function;
  const ocp::Function& ad = hand_written(f).forward_ad();
  Vec p = curved_parameters(def);
  std::mt19937 rng(5);
  const int K = 4, M = 6, T = 10;
  Vec a = points(kPoints, K, rng);
  for (int k = 0; k < kPoints; ++k) a[static_cast<std::size_t>(k * K + 1)] *= 2.5;  // y across the lane
  const ocp::Function::RowPenalty penalty = testing::smooth_row_penalty();
  const int seeds[K] = {0, 1, 2, 3};
  using What = ocp::Function::PenaltyDerivatives;
  for (const What what : {What::kGradient, What::kHessian, What::kGaussNewton}) {
    Vec psi(kPoints * M), grad(kPoints * K), hess(kPoints * T, -1.0);
    Vec psi_ad = psi, grad_ad = grad, hess_ad = hess;
    f.penalized_batch(what, kPoints, a.data(), p.data(), K, seeds, 3, penalty, psi.data(), grad.data(), hess.data(),
                      nullptr);
    ad.penalized_batch(what, kPoints, a.data(), p.data(), K, seeds, 3, penalty, psi_ad.data(), grad_ad.data(),
                       hess_ad.data(), nullptr);
    const std::string kind = std::to_string(static_cast<int>(what));
    expect_near(psi, psi_ad, "psi " + kind);
    expect_near(grad, grad_ad, "gradient " + kind);
    expect_near(hess, hess_ad, "hessian " + kind);
  }
}

}  // namespace
}  // namespace mpcb::primitives

// The two cases DESIGN.md names for safety distances, and what one circle per vehicle would do.
#include <algorithm>
#include <cmath>
#include <random>

#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Stage;
using testing::Vec;

/// max g of the PV constraint with the ego at (50, y_ego, θ_ego) and the other car at
/// (x_other, y_other), both on a straight line.
double worst_pv_row(const Config& cfg, double x_other, double y_other, double y_ego = 0.0,
                    double theta_ego = 0.0, double heading_other = 0.0) {
  Stage s(make_kbm(cfg) + make_pv(cfg, 1), cfg);
  s.ego(ego::kX) = 50.0;
  s.ego(ego::kY) = y_ego;
  s.ego(ego::kTheta) = theta_ego;
  s.ego(ego::kV) = 15.0;
  s.at("pv/1.x") = x_other;
  s.at("pv/1.y") = y_other;
  s.set_param("PV(1).heading", heading_other);
  const Vec g = s.g("PV(1)");
  return *std::max_element(g.begin(), g.end());
}

TEST(SafetyDistance, CarInTheNextLaneBesideTheEgoDoesNotViolate) {
  const Config cfg;
  // 3.5 m beside, at every longitudinal offset: never violated, with room for the barrier.
  for (double dx = -15.0; dx <= 15.0; dx += 0.25) {
    EXPECT_LT(worst_pv_row(cfg, 50.0 + dx, 3.5), -0.5) << "dx " << dx;
    EXPECT_LT(worst_pv_row(cfg, 50.0 + dx, -3.5), -0.5) << "dx " << dx;
  }
  // Nor when either car drifts 0.3 m towards the other inside its lane, or the ego heads 0.05 rad
  // towards it.
  EXPECT_LT(worst_pv_row(cfg, 50.0, 3.2, 0.0), 0.0);
  EXPECT_LT(worst_pv_row(cfg, 50.0, 3.5, 0.3), 0.0);
  EXPECT_LT(worst_pv_row(cfg, 52.0, 3.5, 0.0, 0.05), 0.0);
}

TEST(SafetyDistance, CarAheadInTheSameLaneIsKeptClear) {
  const Config cfg;
  // Centre 4.5 m ahead of the ego's centre of gravity: bumpers 0.15 m apart. Violated.
  EXPECT_GT(worst_pv_row(cfg, 54.5, 0.0), 0.5);
  // Behind, likewise.
  EXPECT_GT(worst_pv_row(cfg, 45.5, 0.0), 0.5);
  // Overlapping footprints violate the most.
  EXPECT_GT(worst_pv_row(cfg, 52.0, 0.0), worst_pv_row(cfg, 54.5, 0.0));
  // A comfortable gap (10 m bumper to bumper) does not.
  EXPECT_LT(worst_pv_row(cfg, 50.0 + 2.25 + 10.0 + 2.25, 0.0), 0.0);
}

TEST(SafetyDistance, OneCirclePerVehicleCannotDoBoth) {
  // Why DESIGN.md asks for several circles: one circle covering a 4.5 × 1.8 m car has radius
  // 2.42 m, so a d_safe that keeps the car ahead clear also flags the car in the next lane.
  Config one;
  one.footprint.ego_circles = 1;
  one.footprint.vehicle_circles = 1;
  EXPECT_GT(worst_pv_row(one, 54.5, 0.0), 0.0);
  EXPECT_GT(worst_pv_row(one, 50.0, 3.5), 0.0);
}

TEST(SafetyDistance, CrossingVehicleAcrossThePath) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_cv(cfg, 1), cfg);
  s.ego(ego::kX) = 50.0;
  s.at("cv/1.heading") = -1.5707963267948966;  // southbound across an eastbound path
  const auto worst = [&](double x, double y) {
    s.at("cv/1.x") = x;
    s.at("cv/1.y") = y;
    const Vec g = s.g("CV(1)");
    return *std::max_element(g.begin(), g.end());
  };
  // Its side 1 m ahead of the ego's front bumper, straddling the path: violated.
  EXPECT_GT(worst(50.0 + 2.25 + 1.0 + 0.9, 0.0), 0.0);
  // Still 5 m short of the path (its front circle at y = 5 m): not violated.
  EXPECT_LT(worst(50.0 + 2.25 + 1.0 + 0.9, 6.5), 0.0);
  // Heading matters: centred 3 m beside the path, along it the car is clear, across it its front
  // reaches towards the path and is not.
  s.at("cv/1.heading") = 0.0;
  EXPECT_LT(worst(53.5, 3.0), 0.0);
  s.at("cv/1.heading") = -1.5707963267948966;
  EXPECT_GT(worst(53.5, 3.0), 0.0);
}

TEST(SafetyDistance, PedestrianCircleAgainstEgoCircles) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_ped(cfg, 1), cfg);
  s.ego(ego::kX) = 50.0;
  const auto worst = [&](double x, double y) {
    s.at("ped/1.x") = x;
    s.at("ped/1.y") = y;
    const Vec g = s.g("PED(1)");
    return *std::max_element(g.begin(), g.end());
  };
  EXPECT_GT(worst(50.0 + 2.25 + 1.0, 0.0), 0.0);  // 1 m in front of the bumper
  EXPECT_GT(worst(50.0, 1.8), 0.0);              // 0.9 m beside the ego's side
  EXPECT_LT(worst(50.0, 3.5), 0.0);              // on the far side of the next lane
  EXPECT_LT(worst(50.0 + 2.25 + 3.0, 0.0), 0.0);  // 3 m ahead of the bumper
}

TEST(SafetyDistance, AvoidObstacleInLaneButNotInTheNextLane) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_avoid(cfg, 0.0, 0.0), cfg);
  s.ego(ego::kX) = 50.0;
  const auto worst = [&](double x, double y) {
    s.set_param("Avoid.x_o", x);
    s.set_param("Avoid.y_o", y);
    const Vec g = s.g("Avoid");
    return *std::max_element(g.begin() + 4, g.end());
  };
  EXPECT_GT(worst(50.0 + 2.25 + 0.75 + 0.5, 0.5), 0.0);  // just ahead, in the lane (offset 0.5 m)
  EXPECT_LT(worst(50.0, 3.5), 0.0);                     // beside, in the next lane
  EXPECT_LT(worst(50.0, 3.0), 0.0);                     // next lane, offset 0.5 m towards the ego
}

}  // namespace
}  // namespace mpcb::primitives

namespace mpcb::primitives {
namespace {

/// The vehicles' distance rows take their barrier sums in the ego's pose from hand-written
/// derivatives (detail/vehicle_circle_rows.hpp); they equal the chain rule over the rows' forward
/// AD (Function's own penalized_batch) for every kind of sum, at poses around the other vehicle
/// (overlapping, near, far, turned), for PV (heading a parameter) and CV (heading a state).
TEST(SafetyDistance, HandWrittenPoseDerivativesEqualForwardAD) {
  const Config cfg;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (const bool crossing : {false, true}) {
    const ocp::Primitive prim = crossing ? make_cv(cfg, 1) : make_pv(cfg, 1);
    const ocp::PrimitiveDefinition& def = *prim.members()[0];
    const ocp::Term* rows = nullptr;
    for (const ocp::Term& t : def.inequalities) {
      if (t.label == "distance") rows = &t;
    }
    ASSERT_NE(rows, nullptr);
    const ocp::Function& f = *rows->function;
    const int K = f.num_args(), M = f.num_outputs(), n = 19;  // two lane blocks and a partial one
    std::vector<double> params(def.parameter_defaults);
    for (std::size_t i = 0; i < def.parameter_names.size(); ++i) {
      if (def.parameter_names[i] == "heading") params[i] = 0.4;
    }
    std::vector<double> a(static_cast<std::size_t>(n * K));
    for (int k = 0; k < n; ++k) {
      double* ak = a.data() + k * K;
      const double reach = k % 3 == 0 ? 1.0 : (k % 3 == 1 ? 4.0 : 12.0);
      ak[0] = 100.0 + reach * u(rng);
      ak[1] = reach * u(rng);
      ak[2] = 0.6 * u(rng);
      ak[3] = 100.0 + u(rng);
      ak[4] = u(rng);
      if (K == 6) ak[5] = 1.2 * u(rng);
    }
    const ocp::Function::RowPenalty penalty = testing::smooth_row_penalty();
    const int seeds[3] = {0, 1, 2};
    using What = ocp::Function::PenaltyDerivatives;
    for (const What what : {What::kGradient, What::kHessian, What::kGaussNewton}) {
      std::vector<double> psi(static_cast<std::size_t>(n * M)), grad(static_cast<std::size_t>(n * 3)),
          hess(static_cast<std::size_t>(n * 6), -7.0);
      std::vector<double> psi_ad = psi, grad_ad = grad, hess_ad = hess;
      f.penalized_batch(what, n, a.data(), params.data(), 3, seeds, 2, penalty, psi.data(), grad.data(), hess.data(),
                        nullptr);
      f.Function::penalized_batch(what, n, a.data(), params.data(), 3, seeds, 2, penalty, psi_ad.data(),
                                  grad_ad.data(), hess_ad.data(), nullptr);
      for (std::size_t i = 0; i < psi.size(); ++i) EXPECT_NEAR(psi[i], psi_ad[i], 1e-12 * (1.0 + std::abs(psi_ad[i])));
      for (std::size_t i = 0; i < grad.size(); ++i) {
        EXPECT_NEAR(grad[i], grad_ad[i], 1e-10 * (1.0 + std::abs(grad_ad[i]))) << "grad " << i;
      }
      for (std::size_t i = 0; i < hess.size(); ++i) {
        EXPECT_NEAR(hess[i], hess_ad[i], 1e-10 * (1.0 + std::abs(hess_ad[i]))) << "hess " << i;
      }
      ++compared;
    }
    // Other directions go to the AD: the agent's position too.
    const int all[5] = {0, 1, 2, 3, 4};
    std::vector<double> psi(static_cast<std::size_t>(n * M)), grad(static_cast<std::size_t>(n * 5)),
        hess(static_cast<std::size_t>(n * 15)), psi_ad = psi, grad_ad = grad, hess_ad = hess;
    f.penalized_batch(What::kHessian, n, a.data(), params.data(), 5, all, 0, penalty, psi.data(), grad.data(),
                      hess.data(), nullptr);
    f.Function::penalized_batch(What::kHessian, n, a.data(), params.data(), 5, all, 0, penalty, psi_ad.data(),
                                grad_ad.data(), hess_ad.data(), nullptr);
    for (std::size_t i = 0; i < grad.size(); ++i) EXPECT_NEAR(grad[i], grad_ad[i], 1e-10 * (1.0 + std::abs(grad_ad[i])));
    for (std::size_t i = 0; i < hess.size(); ++i) EXPECT_NEAR(hess[i], hess_ad[i], 1e-10 * (1.0 + std::abs(hess_ad[i])));
  }
  EXPECT_EQ(compared, 6);
}

/// As the other vehicle moves (its x, y and, for CV, heading along a direction t), the pose
/// gradient's derivative computed in the second-order passes equals a central difference of the
/// forward-AD gradient; the gradient pass, which has no ψ'', gives the default forward difference.
TEST(SafetyDistance, TheGradientsChangeAsTheOtherVehicleMovesIsExact) {
  const Config cfg;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const bool crossing : {false, true}) {
    const ocp::Primitive prim = crossing ? make_cv(cfg, 1) : make_pv(cfg, 1);
    const ocp::PrimitiveDefinition& def = *prim.members()[0];
    const ocp::Function* f = nullptr;
    for (const ocp::Term& t : def.inequalities) {
      if (t.label == "distance") f = t.function.get();
    }
    ASSERT_NE(f, nullptr);
    const int K = f->num_args(), M = f->num_outputs(), n = 13;
    std::vector<double> params(def.parameter_defaults);
    for (std::size_t i = 0; i < def.parameter_names.size(); ++i) {
      if (def.parameter_names[i] == "heading") params[i] = -0.3;
    }
    std::vector<double> a(static_cast<std::size_t>(n * K)), t(a.size(), 0.0);
    for (int k = 0; k < n; ++k) {
      double* ak = a.data() + k * K;
      const double reach = k % 2 == 0 ? 2.0 : 6.0;
      ak[0] = 50.0 + reach * u(rng);
      ak[1] = reach * u(rng);
      ak[2] = 0.5 * u(rng);
      ak[3] = 50.0 + u(rng);
      ak[4] = u(rng);
      if (K == 6) ak[5] = u(rng);
      for (int i = 3; i < K; ++i) t[static_cast<std::size_t>(k * K + i)] = 10.0 * u(rng);
    }
    // A barrier-like penalty: slope and curvature grow towards the constraint.
    const ocp::Function::RowPenalty penalty{
        [](const void*, int, const double* g, int count, double* psi, double* slope, double* curvature) {
          for (int l = 0; l < count; ++l) {
            const double s = 4.0 - g[l];  // the rows stay below 4 m here
            psi[l] = -std::log(s);
            slope[l] = 1.0 / s;
            curvature[l] = 1.0 / (s * s);
          }
        },
        nullptr};
    const int seeds[3] = {0, 1, 2};
    using What = ocp::Function::PenaltyDerivatives;
    std::vector<double> psi(static_cast<std::size_t>(n * M)), grad(static_cast<std::size_t>(n * 3)),
        hess(static_cast<std::size_t>(n * 6)), plus = grad, minus = grad;
    const auto ad_gradient = [&](double e, std::vector<double>& out) {
      std::vector<double> moved = a;
      for (std::size_t i = 0; i < a.size(); ++i) moved[i] += e * t[i];
      f->Function::penalized_batch(What::kGradient, n, moved.data(), params.data(), 3, seeds, 0, penalty,
                                   psi.data(), out.data(), nullptr, nullptr);
    };
    const double e = 1e-6;
    ad_gradient(e, plus);
    ad_gradient(-e, minus);
    double largest = 0.0;
    for (const What what : {What::kHessian, What::kGaussNewton, What::kGradient}) {
      std::vector<double> moved(static_cast<std::size_t>(n * 3), -7.0);
      const ocp::Function::GradientTangent tangent{t.data(), 1e-8, moved.data()};
      f->penalized_batch(what, n, a.data(), params.data(), 3, seeds, 0, penalty, psi.data(), grad.data(), hess.data(),
                         &tangent);
      const double tolerance = what == What::kGradient ? 1e-5 : 1e-7;
      for (std::size_t i = 0; i < moved.size(); ++i) {
        const double reference = (plus[i] - minus[i]) / (2.0 * e);
        EXPECT_NEAR(moved[i], reference, tolerance * (1.0 + std::abs(reference)))
            << (crossing ? "CV" : "PV") << " entry " << i << " of pass " << static_cast<int>(what);
        largest = std::max(largest, std::abs(reference));
      }
    }
    EXPECT_GT(largest, 1e-2) << "the gradients did not move with the other vehicle";
  }
}

}  // namespace
}  // namespace mpcb::primitives

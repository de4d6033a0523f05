// The batched stage evaluation (Function::jacobian_batch, Problem::stage_gradients) against the
// per-stage calls it replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ocp/test/test_primitives.hpp"

namespace mpcb::ocp {
namespace {

using Vec = std::vector<double>;

/// Values, Jacobian columns and gradients are the same operations in the same order as per stage,
/// in another instantiation of the AD (other seed counts), where the compiler may fuse other
/// multiply-adds: equal to a few ulps (1e-15 relative to max(1, |value|)). (A stage's bits never depend on the other stages of its
/// batch: test/lane_test.cpp.)
void expect_equal(double batch, double stage, const std::string& what) {
  EXPECT_LE(std::abs(batch - stage), 1e-15 * std::max(1.0, std::abs(stage)))
      << what << ": batch " << batch << " vs per stage " << stage;
}
/// Sums over stages and terms are added in another order: relative 1e-14.
void expect_close(double batch, double stage, const std::string& what) {
  EXPECT_LE(std::abs(batch - stage), 1e-14 * std::max(1.0, std::abs(stage)))
      << what << ": batch " << batch << " vs per stage " << stage;
}

struct SmoothPenalty {
  void operator()(double g, int row, double& psi, double& slope) const {
    const double w = 1.0 + 0.1 * row;
    psi = w * std::log1p(std::exp(g));
    slope = w / (1.0 + std::exp(-g));
  }
};

/// Terms with no controlled argument (S = 0) and a term too wide for reduced directions
/// (K = 14 > 12: the default jacobian_batch path picks columns of the full Jacobian).
Primitive observer() {
  Primitive p("observer");
  p.add_stage_cost("agent_only", make_function<2, 1>([](const auto* a, const double*, auto* y) {
                     y[0] = 0.1 * square(a[0]) + sin(a[1]);
                   }),
                   {"agent/0.x", "agent/0.vx"});
  p.add_inequality("agent_bound", make_function<1, 1>([](const auto* a, const double*, auto* y) {
                     y[0] = a[0] - 100.0;
                   }),
                   {"agent/0.y"});
  std::vector<std::string> wide = {"car.px", "car.py", "car.th", "car.v", "car.a", "car.delta",
                                   "car.w", "car.s", "u.steer_rate", "u.jerk"};
  for (const char* v : {"x", "y", "vx", "vy"}) wide.push_back(std::string("agent/1.") + v);
  p.add_inequality("wide", make_function<14, 2>([](const auto* a, const double*, auto* y) {
                     auto s = a[0] * 0.0;
                     for (int i = 0; i < 14; ++i) s = s + (0.01 * (i + 1)) * a[i] * a[(i + 3) % 14];
                     y[0] = tanh(s) - 2.0;
                     y[1] = 0.01 * cos(a[2] - a[11]) * a[13] - 1.0;
                   }),
                   wide);
  return p;
}

Problem make_problem() {
  Primitive p = testing::vehicle() + testing::tracker() + testing::speed() + testing::agent(0) +
                testing::agent(1) + observer();
  return Problem(p, testing::two_inputs(), {});
}

/// N random stages, the agents' states part of z as a solver's trajectory has them.
Vec random_stages(const Problem& prob, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec Z(static_cast<std::size_t>(n * prob.nz()));
  for (double& v : Z) v = u(rng);
  for (int k = 0; k < n; ++k) {
    Z[static_cast<std::size_t>(k * prob.nz() + prob.index_of("car.v"))] = 8.0 + u(rng);
    Z[static_cast<std::size_t>(k * prob.nz() + prob.index_of("agent/0.x"))] = 5.0 + u(rng);
  }
  return Z;
}

TEST(Batch, JacobianBatchEqualsJacobianInTheChosenDirections) {
  const Problem prob = make_problem();
  const Primitive& prim = prob.primitive();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& member : prim.members()) {
    std::vector<const Term*> terms;
    for (const Term& t : member->stage_costs) terms.push_back(&t);
    for (const Term& t : member->inequalities) terms.push_back(&t);
    for (const StateBlock& b : member->blocks) {
      for (const Term& t : b.dynamics) terms.push_back(&t);
    }
    for (const Term* t : terms) {
      const Function& f = *t->function;
      const int K = f.num_args(), M = f.num_outputs(), n = 5;
      Vec a(static_cast<std::size_t>(n * K));
      for (double& v : a) v = u(rng);
      Vec params(prob.parameters().begin(), prob.parameters().end());
      // every subset of directions for small K, a few for large
      const int subsets = K <= 6 ? (1 << K) - 1 : 16;
      for (int mask_i = 1; mask_i <= subsets; ++mask_i) {
        const unsigned mask = K <= 6 ? static_cast<unsigned>(mask_i)
                                     : (mask_i == 1 ? (1u << K) - 1 : static_cast<unsigned>(rng()) & ((1u << K) - 1));
        std::vector<int> seeds;
        for (int i = 0; i < K; ++i) {
          if (mask & (1u << i)) seeds.push_back(i);
        }
        if (seeds.empty()) continue;
        const int S = static_cast<int>(seeds.size());
        Vec y(static_cast<std::size_t>(n * M)), jac(static_cast<std::size_t>(n * M * S));
        // parameters of the first member suffice: the test terms read at most their own
        f.jacobian_batch(n, a.data(), params.data(), S, seeds.data(), y.data(), jac.data());
        for (int k = 0; k < n; ++k) {
          Vec y1(static_cast<std::size_t>(M)), j1(static_cast<std::size_t>(M * K));
          f.jacobian(a.data() + k * K, params.data(), y1.data(), j1.data());
          for (int r = 0; r < M; ++r) {
            const std::string what = member->name + "/" + t->label + " row " + std::to_string(r);
            expect_equal(y[static_cast<std::size_t>(k * M + r)], y1[static_cast<std::size_t>(r)], what);
            for (int s = 0; s < S; ++s) {
              expect_equal(jac[static_cast<std::size_t>(k * M * S + r * S + s)],
                           j1[static_cast<std::size_t>(r * K + seeds[static_cast<std::size_t>(s)])],
                           what + " d/da" + std::to_string(seeds[static_cast<std::size_t>(s)]));
            }
          }
        }
      }
    }
  }
}

TEST(Batch, StageGradientsEqualThePerStageCalls) {
  const Problem prob = make_problem();
  const int nz = prob.nz(), n = 77;  // not a multiple of the chunk
  const Vec Z = random_stages(prob, n, 3);
  const SmoothPenalty pen;
  Vec G_all(Z.size(), 0.5), G_ctrl(Z.size(), 0.5), G_ref(Z.size(), 0.5);
  const double total_all = prob.stage_gradients(n, Z.data(), nz, pen, G_all.data(), nz);
  const double total_ctrl =
      prob.stage_gradients(n, Z.data(), nz, pen, G_ctrl.data(), nz, Directions::kControlled);
  double total_ref = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* z = Z.data() + k * nz;
    double* g = G_ref.data() + k * nz;
    total_ref += prob.stage_cost(z);
    prob.stage_cost_gradient(z, g);
    total_ref += prob.penalized_inequalities(z, pen, g);
  }
  expect_close(total_all, total_ref, "total");
  expect_close(total_ctrl, total_ref, "total (controlled)");
  std::vector<char> controlled(static_cast<std::size_t>(nz), 1);
  for (const BlockLayout& b : prob.blocks()) {
    for (int v = 0; v < b.size(); ++v) controlled[static_cast<std::size_t>(b.offset + v)] = b.controlled;
  }
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < nz; ++i) {
      const auto j = static_cast<std::size_t>(k * nz + i);
      expect_equal(G_all[j], G_ref[j], "stage " + std::to_string(k) + " entry " + std::to_string(i));
      if (controlled[static_cast<std::size_t>(i)]) {
        expect_equal(G_ctrl[j], G_ref[j], "controlled, stage " + std::to_string(k) + " entry " + std::to_string(i));
      } else {
        EXPECT_EQ(G_ctrl[j], 0.5) << "an uncontrolled entry was written: stage " << k << " entry " << i;
      }
    }
  }
}


/// Function::penalized_batch of the AD terms (rows reduced inside the lanes) equals the base
/// class's reference, hessian_batch/jacobian_batch followed by the chain rule, in all three
/// modes, for every inequality term and a few direction subsets; 13 points (a partial lane block).
TEST(Batch, PenalizedRowsEqualTheChainRuleOfTheRowDerivatives) {
  const Problem prob = make_problem();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Function::RowPenalty penalty{
      [](const void*, int row, const double* g, int count, double* psi, double* slope, double* curvature) {
        for (int l = 0; l < count; ++l) {
          const double w = 1.0 + 0.1 * row, e = std::exp(-g[l]);
          psi[l] = w * std::log1p(std::exp(g[l]));
          slope[l] = w / (1.0 + e);
          curvature[l] = w * e / ((1.0 + e) * (1.0 + e));
        }
      },
      nullptr};
  const Vec params(prob.parameters().begin(), prob.parameters().end());
  int checked = 0;
  for (const auto& member : prob.primitive().members()) {
    for (const Term& t : member->inequalities) {
      const Function& f = *t.function;
      const int K = f.num_args(), M = f.num_outputs(), n = 13;
      Vec a(static_cast<std::size_t>(n * K));
      for (double& v : a) v = 2.0 * u(rng);
      for (const std::vector<int>& seeds : {std::vector<int>{0}, std::vector<int>{0, K - 1}}) {
        const int S = static_cast<int>(seeds.size()) == 2 && K == 1 ? 1 : static_cast<int>(seeds.size());
        const int T = S * (S + 1) / 2;
        for (auto what : {Function::PenaltyDerivatives::kGradient, Function::PenaltyDerivatives::kHessian,
                          Function::PenaltyDerivatives::kGaussNewton}) {
          Vec psi(static_cast<std::size_t>(n * M)), grad(static_cast<std::size_t>(n * S)),
              hess(static_cast<std::size_t>(n * T), 7.0), psi_ref = psi, grad_ref = grad, hess_ref = hess;
          f.penalized_batch(what, n, a.data(), params.data(), S, seeds.data(), 3, penalty, psi.data(),
                            grad.data(), hess.data(), nullptr);
          f.Function::penalized_batch(what, n, a.data(), params.data(), S, seeds.data(), 3, penalty,
                                      psi_ref.data(), grad_ref.data(), hess_ref.data(), nullptr);
          const std::string what_s = t.label + " mode " + std::to_string(static_cast<int>(what));
          for (std::size_t i = 0; i < psi.size(); ++i) expect_equal(psi[i], psi_ref[i], what_s + " psi");
          for (std::size_t i = 0; i < grad.size(); ++i) expect_equal(grad[i], grad_ref[i], what_s + " grad");
          if (what == Function::PenaltyDerivatives::kGradient) {
            for (double h : hess) EXPECT_EQ(h, 7.0) << what_s << ": the triangle was written";
            continue;
          }
          // The reference's triangle of the rows comes from differences of the exact Jacobian
          // (AD terms override hessian_batch exactly, so it is exact here too).
          for (std::size_t i = 0; i < hess.size(); ++i) {
            EXPECT_NEAR(hess[i], hess_ref[i], 1e-12 * std::max(1.0, std::abs(hess_ref[i]))) << what_s << " hess " << i;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 8);
}


/// Function::weighted_hessian_batch of the AD dynamics (the weighted sum formed inside the lanes)
/// equals the base class's sum of hessian_batch()'s, on 11 points with weights of their own.
TEST(Batch, WeightedHessiansEqualTheSumOfTheOutputHessians) {
  const Problem prob = make_problem();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec params(prob.parameters().begin(), prob.parameters().end());
  int checked = 0;
  for (const auto& member : prob.primitive().members()) {
    for (const StateBlock& b : member->blocks) {
      for (const Term& part : b.dynamics) {
        const Function& f = *part.function;
        const int K = f.num_args(), M = f.num_outputs(), n = 11, stride = M + 3;
        Vec a(static_cast<std::size_t>(n * K)), w(static_cast<std::size_t>(n * stride));
        for (double& v : a) v = 2.0 * u(rng);
        for (double& v : w) v = u(rng);
        for (const int step : {1, 2}) {  // every direction, every other one
          std::vector<int> seeds;
          for (int i = 0; i < K; i += step) seeds.push_back(i);
          const int S = static_cast<int>(seeds.size()), T = S * (S + 1) / 2;
          Vec hess(static_cast<std::size_t>(n * T)), ref = hess;
          f.weighted_hessian_batch(n, a.data(), params.data(), S, seeds.data(), w.data(), stride, hess.data());
          f.Function::weighted_hessian_batch(n, a.data(), params.data(), S, seeds.data(), w.data(), stride,
                                             ref.data());
          double scale = 0.0;
          for (double h : ref) scale = std::max(scale, std::abs(h));
          for (std::size_t i = 0; i < hess.size(); ++i) {
            EXPECT_NEAR(hess[i], ref[i], 1e-13 * std::max(1.0, scale)) << b.name << " entry " << i;
          }
          checked += scale > 0.0 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GE(checked, 2) << "too few curved dynamics were checked";
}

/// Problem::propagate_uncontrolled steps the agents as dynamics() stage by stage would, to the
/// bit: blocks whose dynamics read only their own states in one call each (a constant-velocity
/// agent, one that turns), a block that reads another agent's state stage by stage.
TEST(Batch, AgentsPropagateAsStageByStage) {
  Primitive turning("turning");
  turning.add_block("turner", {"x", "y", "heading", "speed"},
                    make_function<2, 4>([](const auto* a, const double*, auto* y) {
                      y[0] = a[1] * cos(a[0]);
                      y[1] = a[1] * sin(a[0]);
                      y[2] = 0.3 + 0.0 * a[0];
                      y[3] = -0.1 * a[1];
                    }),
                    {"turner.heading", "turner.speed"});
  Primitive follower("follower");
  follower.add_block("chaser", {"x"}, make_function<2, 1>([](const auto* a, const double*, auto* y) {
                       y[0] = 0.5 * (a[1] - a[0]);
                     }),
                     {"chaser.x", "turner.x"});
  const Problem prob(testing::vehicle() + testing::tracker() + testing::agent(0) + turning + follower,
                     testing::two_inputs(), {});
  const int nz = prob.nz(), n = 40;
  const double dtau = 0.05;
  Vec Z = random_stages(prob, n + 1, 9), expected = Z;
  Vec f(static_cast<std::size_t>(prob.nx()));
  for (int k = 0; k < n; ++k) {
    const double* z = expected.data() + static_cast<std::ptrdiff_t>(k) * nz;
    double* next = expected.data() + static_cast<std::ptrdiff_t>(k + 1) * nz;
    prob.dynamics(z, f.data(), Blocks::kUncontrolled);
    for (const BlockLayout& b : prob.blocks()) {
      if (b.controlled) continue;
      for (int v = 0; v < b.size(); ++v) next[b.offset + v] = z[b.offset + v] + dtau * f[static_cast<std::size_t>(b.offset + v)];
    }
  }
  prob.propagate_uncontrolled(n, dtau, Z.data(), nz);
  int uncontrolled = 0;
  for (const BlockLayout& b : prob.blocks()) uncontrolled += b.controlled ? 0 : b.size();
  EXPECT_EQ(uncontrolled, 9);
  for (std::size_t j = 0; j < Z.size(); ++j) EXPECT_EQ(Z[j], expected[j]) << "entry " << j;
  EXPECT_NE(Z[static_cast<std::size_t>(n * nz + prob.index_of("chaser.x"))],
            Z[static_cast<std::size_t>(prob.index_of("chaser.x"))]);
}

/// The linearising pass's UncontrolledTangent: as only the agents' states move along a direction,
/// it hands out the derivative of the stage gradients (controlled directions), the central
/// difference of stage_gradients() along it, costs and inequalities alike; terms reading no agent
/// add nothing to it. The problem flags tell where agents' states are read.
TEST(Batch, TheTangentIsHowTheGradientsMoveWithTheAgents) {
  const Problem prob = make_problem();
  ASSERT_TRUE(prob.stage_terms_read_uncontrolled());
  ASSERT_TRUE(prob.uncontrolled_read_by_costs_only());
  const int nz = prob.nz(), n = 45;
  const Vec Z = random_stages(prob, n, 4);
  Vec T(Z.size(), 0.0);  // the agents' motion, zero in every other entry
  for (const BlockLayout& b : prob.blocks()) {
    if (b.controlled) continue;
    for (int k = 0; k < n; ++k) {
      for (int v = 0; v < b.size(); ++v) T[static_cast<std::size_t>(k * nz + b.offset + v)] = 0.3 + 0.1 * v - 0.01 * k;
    }
  }
  const SmoothPenalty pen;
  const auto gradients = [&](double e) {
    Vec moved = Z, G(Z.size(), 0.0);
    for (std::size_t j = 0; j < Z.size(); ++j) moved[j] += e * T[j];
    prob.stage_gradients(n, moved.data(), nz, pen, G.data(), nz, Directions::kControlled);
    return G;
  };
  struct CurvedPenalty {
    void operator()(double g, int row, double& psi, double& slope, double& curvature) const {
      SmoothPenalty{}(g, row, psi, slope);
      const double e = std::exp(-g);
      curvature = (1.0 + 0.1 * row) * e / ((1.0 + e) * (1.0 + e));
    }
  };
  const int nc = prob.nzc();
  Vec G(Z.size(), 0.0), Gt(Z.size(), 0.0), Q(static_cast<std::size_t>(n * nc * nc), 0.0);
  const UncontrolledTangent tangent{T.data(), 1e-7, Gt.data()};
  prob.stage_hessians(n, Z.data(), nz, CurvedPenalty{}, G.data(), nz, Q.data(), nc * nc, ConstraintCurvature::kExact,
                      &tangent);
  const double e = 1e-5;
  const Vec plus = gradients(e), minus = gradients(-e);
  double moved = 0.0;
  for (std::size_t j = 0; j < Z.size(); ++j) {
    const double reference = (plus[j] - minus[j]) / (2.0 * e);
    EXPECT_NEAR(Gt[j], reference, 1e-5 * std::max(1.0, std::abs(reference))) << "entry " << j;
    moved = std::max(moved, std::abs(reference));
  }
  EXPECT_GT(moved, 1e-3) << "no gradient of a term reading agents moved with them";

  // An agent's state in an equality: F then depends on it elsewhere than in costs.
  Primitive equality("equality_reads_agent");
  equality.add_equality("follow", make_function<2, 1>([](const auto* a, const double*, auto* y) {
                          y[0] = a[0] - 0.1 * a[1];
                        }),
                        {"u.jerk", "agent/0.x"});
  const Problem with_equality(testing::vehicle() + testing::agent(0) + equality, testing::two_inputs(), {});
  EXPECT_FALSE(with_equality.uncontrolled_read_by_costs_only());
  const Problem ego_only(testing::vehicle() + testing::tracker(), testing::two_inputs(), {});
  EXPECT_FALSE(ego_only.stage_terms_read_uncontrolled());
  EXPECT_TRUE(ego_only.uncontrolled_read_by_costs_only());
}

}  // namespace
}  // namespace mpcb::ocp

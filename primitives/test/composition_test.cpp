// The paper's worked example ("Example of MPC Composition", turn right with a pedestrian), and
// composition of the library's primitives in general; the curvature setter.
#include "ocp/test/error_of.hpp"
#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Stage;
using testing::Vec;

using ocp::testing::error_of;

TEST(WorkedExample, KbmLkCsPedGivesXegoTimesXpedAndStacksInOrder) {
  const Config cfg;
  const ocp::Primitive kbm = make_kbm(cfg), lk = make_lk(cfg), cs = make_cs(cfg, 5.0),
                       ped = make_ped(cfg, 1);
  Stage s(((kbm + lk) + cs) + ped, cfg);  // eq. 9, folded left
  const ocp::Problem& prob = s.problem;

  // X = X_ego × X_ped
  ASSERT_EQ(prob.blocks().size(), 2u);
  EXPECT_EQ(prob.blocks()[0].name, "ego");
  EXPECT_EQ(prob.blocks()[1].name, "ped/1");
  EXPECT_EQ(prob.blocks()[1].offset, 8);
  EXPECT_EQ(prob.nx(), 12);
  EXPECT_EQ(prob.nu(), 2);
  EXPECT_EQ(prob.horizon().steps, 300);
  EXPECT_EQ(prob.horizon().dt, 0.01);

  // A turning state with the pedestrian close ahead.
  testing::set_driving_state(s, 10.0);
  s.at("ped/1.x") = 18.0;
  s.at("ped/1.y") = -2.0;
  s.at("ped/1.vx") = 0.2;
  s.at("ped/1.vy") = 1.1;
  set_curvature(s.problem, curvature_slots(s.problem), {{0.0, 8.0}, {0.0, -1.0 / 5.25}});

  // f = [f_kbm, f_ped]: each from its own primitive alone.
  Stage ego_only(kbm, cfg), ped_only(make_kbm(cfg) + ped, cfg);
  std::copy(s.z.begin(), s.z.begin() + 8, ego_only.z.begin());
  ego_only.u(input::kDdelta) = s.u(input::kDdelta);
  ego_only.u(input::kDa) = s.u(input::kDa);
  set_curvature(ego_only.problem, curvature_slots(ego_only.problem), {{0.0, 8.0}, {0.0, -1.0 / 5.25}});
  ped_only.z = s.z;
  const Vec f = s.f(), f_ego = ego_only.f(), f_ped = ped_only.f();
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[static_cast<std::size_t>(i)], f_ego[static_cast<std::size_t>(i)]) << i;
  for (int i = 8; i < 12; ++i) EXPECT_EQ(f[static_cast<std::size_t>(i)], f_ped[static_cast<std::size_t>(i)]) << i;

  // J = J_lk + J_cs + J_ped. Table I gives PED the cost {‖v‖²}_Q_ped while the example's text
  // writes J = J_lk + J_cs; with Q_ped = 0 the two agree exactly.
  const double total = prob.stage_cost(s.z.data());
  EXPECT_DOUBLE_EQ(total, s.cost("LK") + s.cost("CS") + s.cost("PED(1)"));
  EXPECT_EQ(s.cost("KBM"), 0.0);
  EXPECT_GT(s.cost("PED(1)"), 0.0);
  s.set_param("PED(1).q_speed", 0.0);
  EXPECT_DOUBLE_EQ(prob.stage_cost(s.z.data()), s.cost("LK") + s.cost("CS"));

  // g = [g_lk, g_cs, g_ped], in that order.
  ASSERT_EQ(prob.ng(), 6 + 4 + 3);  // CS: 2 acceleration bounds, 2 of the friction circle
  const auto m = prob.members();
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[1].name, "LK");
  EXPECT_EQ(m[1].inequality_offset, 0);
  EXPECT_EQ(m[1].num_inequalities, 6);
  EXPECT_EQ(m[2].name, "CS");
  EXPECT_EQ(m[2].inequality_offset, 6);
  EXPECT_EQ(m[2].num_inequalities, 4);
  EXPECT_EQ(m[3].name, "PED(1)");
  EXPECT_EQ(m[3].inequality_offset, 10);
  EXPECT_EQ(m[3].num_inequalities, 3);
  Vec g(static_cast<std::size_t>(prob.ng()));
  prob.inequalities(s.z.data(), g.data());
  Vec stacked = s.g("LK");
  for (double v : s.g("CS")) stacked.push_back(v);
  for (double v : s.g("PED(1)")) stacked.push_back(v);
  EXPECT_EQ(g, stacked);
  const auto labels = prob.inequality_labels();
  EXPECT_EQ(labels[0], "LK/bounds[0]");
  EXPECT_EQ(labels[6], "CS/accel_bounds[0]");
  EXPECT_EQ(labels[8], "CS/friction_circle[0]");
  EXPECT_EQ(labels[10], "PED(1)/distance[0]");
}

TEST(Composition, TheLargestDrivingSetCloses) {
  const Config cfg;
  const ocp::Primitive p = make_dbm(cfg) + make_lc(cfg, 3.5, "pv/7") + make_acc(cfg, 8) +
                           make_pv(cfg, 7) + make_pv(cfg, 8) + make_cv(cfg, 1) + make_ped(cfg, 2) +
                           make_ped(cfg, 3);
  const ocp::Problem prob(p, input_space(), cfg.horizon);
  EXPECT_EQ(prob.nx(), 8 + 5 * 4);
  EXPECT_EQ(prob.ng(), 7 + 5 + 9 + 9 + 9 + 3 + 3);  // LC: 4 footprint, 2 δ, 1 target row; ACC: 2 a, 2 grip, lead
  const CurvatureSlots slots = curvature_slots(prob);
  EXPECT_EQ(slots.count, 3);  // DBM, LC and CV (its block moves along the curved path)
}

TEST(Composition, AccWithoutItsLeadVehicleNamesTheMissingBlock) {
  const Config cfg;
  const std::string msg = error_of([&] {
    (void)ocp::Problem(make_kbm(cfg) + make_lk(cfg) + make_acc(cfg, 9), input_space(), cfg.horizon);
  });
  EXPECT_NE(msg.find("'ACC'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("block 'pv/9'"), std::string::npos) << msg;
}

TEST(Composition, KbmAndDbmBringTheSameBlockSoOnlyOneFits) {
  const Config cfg;
  const std::string msg = error_of([&] { (void)(make_kbm(cfg) + make_dbm(cfg)); });
  EXPECT_NE(msg.find("block 'ego'"), std::string::npos) << msg;
  // Switching keeps the layout: the same composition with either model has the same blocks.
  const ocp::Problem a(make_kbm(cfg) + make_lk(cfg) + make_cs(cfg, 5.0) + make_pv(cfg, 1),
                       input_space(), cfg.horizon);
  const ocp::Problem b(make_dbm(cfg) + make_lk(cfg) + make_cs(cfg, 5.0) + make_pv(cfg, 1),
                       input_space(), cfg.horizon);
  ASSERT_EQ(a.nx(), b.nx());
  for (std::size_t i = 0; i < a.blocks().size(); ++i) {
    EXPECT_EQ(a.blocks()[i].name, b.blocks()[i].name);
    EXPECT_EQ(a.blocks()[i].variables, b.blocks()[i].variables);
    EXPECT_EQ(a.blocks()[i].offset, b.blocks()[i].offset);
  }
}

TEST(Composition, TwoLateralPrimitivesAreRefused) {
  const Config cfg;
  const std::string msg = error_of([&] {
    (void)ocp::Problem(make_kbm(cfg) + make_lk(cfg) + make_avoid(cfg, 10.0, 0.0), input_space(),
                       cfg.horizon);
  });
  EXPECT_NE(msg.find("'LK', 'Avoid'"), std::string::npos) << msg;
}

TEST(Composition, SafetyPrimitivesAreNamedByKindAndId) {
  const Config cfg;
  EXPECT_EQ(make_ped(cfg, 3).members()[0]->name, "PED(3)");
  EXPECT_EQ(make_pv(cfg, 7).members()[0]->blocks[0].name, "pv/7");
  EXPECT_EQ(make_cv(cfg, 1).members()[0]->blocks[0].name, "cv/1");
  EXPECT_EQ(make_cv(cfg, 1).members()[0]->exclusive_group, "");
  EXPECT_EQ(make_acc(cfg, 1).members()[0]->exclusive_group, kLongitudinalGroup);
  EXPECT_EQ(make_avoid(cfg, 0, 0).members()[0]->exclusive_group, kLateralGroup);
  EXPECT_EQ(make_dbm(cfg).members()[0]->exclusive_group, kEgoModelGroup);
}

// --- curvature ------------------------------------------------------------------------------

/// κ(s) as the model sees it: f_θ = r − κ ṡ with r = 0, θ = y = vy = 0, v = 1 gives −κ(s).
double model_kappa(Stage& s, double at) {
  s.z.assign(s.z.size(), 0.0);
  s.ego(ego::kX) = at;
  s.ego(ego::kV) = 1.0;
  return -s.f()[ego::kTheta];
}

TEST(Curvature, ProfileIsWrittenIntoEveryMemberAndSmoothedAtSteps) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_lk(cfg) + make_cs(cfg, 5.0), cfg);
  const CurvatureSlots slots = curvature_slots(s.problem);
  ASSERT_EQ(slots.count, 2);
  EXPECT_EQ(model_kappa(s, 50.0), 0.0);  // straight by default
  const CurvatureProfile profile{{0.0, 20.0, 28.25}, {0.0, -0.19, 0.0}};
  EXPECT_TRUE(set_curvature(s.problem, slots, profile));
  EXPECT_NEAR(model_kappa(s, 10.0), 0.0, 1e-6);
  EXPECT_NEAR(model_kappa(s, 24.0), -0.19, 2e-4);
  EXPECT_NEAR(model_kappa(s, 40.0), 0.0, 1e-6);
  EXPECT_NEAR(model_kappa(s, 20.0), -0.095, 1e-7);  // half way up the step
  EXPECT_NEAR(model_kappa(s, -100.0), 0.0, 1e-12);   // κ_0 extends backwards
  // LK's θ̇ sees the same κ: with only q_theta_dot, J = (r − κ ṡ)² = κ².
  for (const char* q : {"q_y", "q_theta", "q_delta", "q_delta_dot"}) s.set_param(std::string("LK.") + q, 0.0);
  s.set_param("LK.q_theta_dot", 1.0);
  model_kappa(s, 24.0);
  EXPECT_NEAR(s.cost("LK"), 0.19 * 0.19, 1e-4);
}

TEST(Curvature, SegmentsBehindAreSkippedAndTooManyAreReported) {
  const Config cfg;
  Stage s(make_kbm(cfg), cfg);
  const CurvatureSlots slots = curvature_slots(s.problem);
  CurvatureProfile many;
  for (int i = 0; i < 12; ++i) {
    many.s_start.push_back(10.0 * i);
    many.kappa.push_back(0.01 * i);
  }
  EXPECT_FALSE(set_curvature(s.problem, slots, many));  // 12 segments, 8 fit
  EXPECT_NEAR(model_kappa(s, 75.0), 0.07, 1e-6);
  EXPECT_NEAR(model_kappa(s, 105.0), 0.07, 1e-6);       // the last written one extends
  EXPECT_TRUE(set_curvature(s.problem, slots, many, 45.0));  // from segment 4 on: 8 fit
  EXPECT_NEAR(model_kappa(s, 47.0), 0.04, 1e-4);
  EXPECT_NEAR(model_kappa(s, 115.0), 0.11, 1e-6);
  EXPECT_NEAR(model_kappa(s, 0.0), 0.04, 1e-6);  // what lies behind s_from is no longer known
  EXPECT_TRUE(set_curvature(s.problem, slots, {}));
  EXPECT_EQ(model_kappa(s, 47.0), 0.0);

  EXPECT_THROW(set_curvature(s.problem, slots, {{0.0, 1.0}, {0.1}}), std::invalid_argument);
  EXPECT_THROW(set_curvature(s.problem, slots, {{0.0, 0.0}, {0.1, 0.2}}), std::invalid_argument);
}

}  // namespace
}  // namespace mpcb::primitives

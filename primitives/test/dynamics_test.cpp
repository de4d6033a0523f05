// KBM and DBM: they agree where both are valid, and both stay finite at any speed.
#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::Stage;
using testing::Vec;

/// Euler rollout with the horizon's step, inputs from `u(t)`; returns the final ego state.
template <class Input>
Vec rollout(Stage& s, double duration, Input u) {
  const double dt = s.problem.horizon().dt;
  const int steps = static_cast<int>(duration / dt + 0.5);
  for (int k = 0; k < steps; ++k) {
    u(k * dt, s.u(input::kDdelta), s.u(input::kDa));
    const Vec f = s.f();
    for (int i = 0; i < s.problem.nx(); ++i) s.z[static_cast<std::size_t>(i)] += dt * f[static_cast<std::size_t>(i)];
  }
  return Vec(s.z.begin(), s.z.begin() + ego::kSize);
}

TEST(EgoModels, SharedRowsAreIdentical) {
  const Config cfg;
  Stage k(make_kbm(cfg), cfg), d(make_dbm(cfg), cfg);
  testing::set_driving_state(k);
  d.z = k.z;
  const CurvatureProfile profile{{0.0, 15.0}, {0.0, 0.05}};
  set_curvature(k.problem, curvature_slots(k.problem), profile);
  set_curvature(d.problem, curvature_slots(d.problem), profile);
  const Vec fk = k.f(), fd = d.f();
  for (int i = 0; i < ego::kVy; ++i) EXPECT_EQ(fk[static_cast<std::size_t>(i)], fd[static_cast<std::size_t>(i)]) << ego::kNames[static_cast<std::size_t>(i)];
}

TEST(EgoModels, KbmAndDbmAgreeAtModerateSpeedAndSmallSteering) {
  const Config cfg;
  Stage k(make_kbm(cfg), cfg), d(make_dbm(cfg), cfg);
  k.ego(ego::kX) = 0.0;
  k.ego(ego::kV) = 5.0;
  d.z = k.z;
  // Steer to 0.03 rad over 0.5 s, hold, with a gentle acceleration: a_y ≈ v² δ / L ≈ 0.3 m/s².
  const auto inputs = [](double t, double& ddelta, double& da) {
    ddelta = t < 0.5 ? 0.06 : 0.0;
    da = t < 1.0 ? 0.3 : 0.0;
  };
  const Vec xk = rollout(k, 3.0, inputs), xd = rollout(d, 3.0, inputs);
  EXPECT_NEAR(xk[ego::kX], xd[ego::kX], 0.02);
  // DBM understeers a little (K a_y ≈ 0.002 rad/(m/s²) · 0.3) and builds its yaw rate up with the
  // tyre lag: some 4 % less lateral displacement after 3 s.
  EXPECT_NEAR(xk[ego::kY], xd[ego::kY], 0.06 * std::abs(xk[ego::kY]));
  EXPECT_NEAR(xk[ego::kTheta], xd[ego::kTheta], 0.005);
  EXPECT_NEAR(xk[ego::kVy], xd[ego::kVy], 0.02);
  EXPECT_NEAR(xk[ego::kR], xd[ego::kR], 0.002);
  EXPECT_GT(xk[ego::kTheta], 0.1);  // it did turn, so the comparison means something
}

TEST(EgoModels, DbmSteadyStateIsKinematicAtLowLateralAcceleration) {
  // At a DBM steady state (v̇y = ṙ = 0) with small δ, r is the kinematic v tanδ / L up to the
  // understeer, and KBM's lag rows are then small.
  const Config cfg;
  Stage d(make_dbm(cfg), cfg);
  d.ego(ego::kV) = 6.0;
  d.ego(ego::kDelta) = 0.02;
  for (int k = 0; k < 2000; ++k) {  // settle vy, r with δ held
    const Vec f = d.f();
    d.ego(ego::kVy) += 0.001 * f[ego::kVy];
    d.ego(ego::kR) += 0.001 * f[ego::kR];
  }
  const double r_kin = 6.0 * std::tan(0.02) / 2.7;
  EXPECT_NEAR(d.ego(ego::kR), r_kin, 0.03 * r_kin);
  Stage k(make_kbm(cfg), cfg);
  k.z = d.z;
  const Vec fk = k.f();
  EXPECT_LT(std::abs(fk[ego::kR]) * cfg.kbm.lag_time, 0.03 * r_kin);
}

TEST(EgoModels, FiniteAtStandstillAndReversing) {
  const Config cfg;
  for (const ocp::Primitive& p : {make_kbm(cfg), make_dbm(cfg)}) {
    Stage s(p, cfg);
    set_curvature(s.problem, curvature_slots(s.problem), {{0.0}, {0.2}});
    for (const double v : {0.0, 1e-12, -0.5}) {
      for (const double vy : {0.0, 0.3}) {
        s.z.assign(s.z.size(), 0.0);
        s.ego(ego::kV) = v;
        s.ego(ego::kVy) = vy;
        s.ego(ego::kR) = 0.4;
        s.ego(ego::kDelta) = 0.5;
        s.ego(ego::kY) = 6.0;  // beyond the centre of curvature (1/κ = 5 m): metric floored
        const Vec f = s.f();
        for (double fi : f) EXPECT_TRUE(std::isfinite(fi)) << p.describe() << " v=" << v;
        Vec jac(static_cast<std::size_t>(s.problem.nx() * s.problem.nz()));
        s.problem.dynamics_jacobian(s.z.data(), jac.data());
        for (double j : jac) EXPECT_TRUE(std::isfinite(j)) << p.describe() << " v=" << v;
      }
    }
  }
}

/// The PV block pv/1 rolled out with the ego for `duration`: (x, vx) at its end.
std::pair<double, double> pv_rollout(Stage& s, double duration) {
  rollout(s, duration, [](double, double& ddelta, double& da) { ddelta = da = 0.0; });
  return {s.at("pv/1.x"), s.at("pv/1.vx")};
}

TEST(AgentBlocks, AVehicleObservedBrakingIsPredictedToAStandstill) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_pv(cfg, 1), cfg);
  s.at("pv/1.vx") = 10.0;
  s.set_param("PV(1).braking", -5.0);
  const auto [x, vx] = pv_rollout(s, 3.0);
  // 10 m/s at 5 m/s² stops after 2 s and 10 m; the fade near a standstill costs a little of both.
  EXPECT_NEAR(x, 10.0, 1.0);
  EXPECT_GE(vx, 0.0) << "not reversed";
  EXPECT_LT(vx, 0.3);
}

TEST(AgentBlocks, WithoutBrakingThePvBlockKeepsItsVelocity) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_pv(cfg, 1), cfg);
  s.at("pv/1.vx") = 10.0;
  s.at("pv/1.vy") = 0.5;
  EXPECT_EQ(s.param("PV(1).braking"), 0.0);
  const Vec f = s.f();
  EXPECT_EQ(f[static_cast<std::size_t>(s.problem.index_of("pv/1.vx"))], 0.0) << "exactly Table I's";
  const auto [x, vx] = pv_rollout(s, 3.0);
  EXPECT_NEAR(x, 30.0, 1e-9);
  EXPECT_EQ(vx, 10.0);
  Config table_i;
  table_i.pv.predict_braking = false;
  const Stage plain(make_kbm(table_i) + make_pv(table_i, 1), table_i);
  EXPECT_THROW(plain.param("PV(1).braking"), std::exception) << "no braking parameter";
}

}  // namespace
}  // namespace mpcb::primitives

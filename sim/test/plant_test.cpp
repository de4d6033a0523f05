#include <gtest/gtest.h>

#include "sim/drive/plant.hpp"

namespace mpcb::sim {
namespace {

void run(Plant& plant, double delta_cmd, double a_cmd, double seconds) {
  const int cycles = static_cast<int>(std::lround(seconds / 0.01));
  for (int k = 0; k < cycles; ++k) {
    plant.set_command(delta_cmd, a_cmd, 0.01);
    for (int j = 0; j < 10; ++j) plant.step(0.001);
  }
}

TEST(Plant, ActuatorsAreRateLimitedAndSaturated) {
  Plant plant(VehicleParams{}, PlantState{0, 0, 0, 10.0});
  plant.set_command(0.5, 3.0, 0.01);
  for (int j = 0; j < 10; ++j) plant.step(0.001);
  EXPECT_NEAR(plant.state().delta, 0.01, 1e-12);  // |δ̇| ≤ 1 rad/s
  EXPECT_NEAR(plant.state().a, 0.15, 1e-12);      // |ȧ| ≤ 15 m/s³
  run(plant, 2.0, 10.0, 1.0);
  EXPECT_NEAR(plant.state().delta, 0.6, 1e-12);
  EXPECT_NEAR(plant.state().a, 3.0, 1e-12);
  run(plant, -2.0, -20.0, 0.3);
  EXPECT_NEAR(plant.state().a, 3.0 - 0.3 * 15.0, 1e-9);
}

TEST(Plant, CommandWithinLimitsIsReachedExactlyAtTheEndOfThePeriod) {
  Plant plant(VehicleParams{}, PlantState{0, 0, 0, 10.0, 0, 0, 0.5, 0.1});
  plant.set_command(0.1 + 0.3 * 0.01, 0.5 - 4.0 * 0.01, 0.01);
  for (int j = 0; j < 10; ++j) plant.step(0.001);
  EXPECT_NEAR(plant.state().delta, 0.103, 1e-12);
  EXPECT_NEAR(plant.state().a, 0.46, 1e-12);
}

TEST(Plant, ASlipperyRoadLimitsTheBraking) {
  VehicleParams slippery;
  slippery.mu = 0.3;
  Plant dry(VehicleParams{}, PlantState{0, 0, 0, 20.0, 0, 0, -8.0, 0}),
      wet(slippery, PlantState{0, 0, 0, 20.0, 0, 0, -8.0, 0});
  run(dry, 0.0, -8.0, 1.0);
  run(wet, 0.0, -8.0, 1.0);
  EXPECT_NEAR(dry.state().v, 12.0, 1e-6);            // the commanded −8 m/s²
  EXPECT_NEAR(wet.state().v, 20.0 - 0.3 * 9.81, 1e-6);  // at most μ·g
}

TEST(Plant, KinematicCorneringAtWalkingPace) {
  // Below 1 m/s the plant is the kinematic single track: r = v tan δ / L, v_y = l_r r.
  const VehicleParams p;
  Plant plant(p, PlantState{0, 0, 0, 0.8, 0, 0, 0, 0.3});
  run(plant, 0.3, 0.0, 2.0);
  const PlantState& s = plant.state();
  EXPECT_NEAR(s.v, 0.8, 1e-9);
  EXPECT_NEAR(s.yaw_rate, 0.8 * std::tan(0.3) / p.wheelbase(), 1e-6);
  EXPECT_NEAR(s.vy, p.lr * s.yaw_rate, 1e-6);
}

TEST(Plant, DynamicSteadyStateMatchesTheLinearBicycle) {
  // At speed and small slip the plant is the linear single track: r = v δ / (L + K v²),
  // K = m/L (l_r/C_f − l_f/C_r) the understeer gradient.
  const VehicleParams p;
  const double v0 = 20.0, delta = 0.01;
  Plant plant(p, PlantState{0, 0, 0, v0, 0, 0, 0, delta});
  run(plant, delta, 0.0, 3.0);
  const PlantState& s = plant.state();
  const double L = p.wheelbase();
  const double K = p.mass / L * (p.lr / p.cf - p.lf / p.cr);
  EXPECT_NEAR(s.yaw_rate, s.v * delta / (L + K * s.v * s.v), 2e-3 * s.yaw_rate);
  EXPECT_GT(std::abs(s.vy), 1e-3);  // a dynamic model has body slip that the kinematic lacks
}

TEST(Plant, BrakingToStandstillThroughTheBlendStaysFiniteAndDoesNotReverse) {
  Plant plant(VehicleParams{}, PlantState{0, 0, 0, 6.0, 0, 0, 0, 0.0});
  run(plant, 0.2, -4.0, 4.0);
  const PlantState& s = plant.state();
  EXPECT_TRUE(s.finite());
  EXPECT_EQ(s.v, 0.0);
  EXPECT_EQ(s.yaw_rate, 0.0);
  const double x = s.x;
  run(plant, 0.2, -4.0, 1.0);
  EXPECT_EQ(plant.state().x, x);
}

TEST(Plant, HardSteeringAtSpeedSaturatesTheTyres) {
  // Full lock at 20 m/s: linear tyres would give a lateral acceleration far beyond μg.
  Plant plant(VehicleParams{}, PlantState{0, 0, 0, 20.0});
  run(plant, 0.6, 0.0, 1.5);
  const PlantState& s = plant.state();
  EXPECT_TRUE(s.finite());
  EXPECT_LT(std::abs(s.v * s.yaw_rate), 1.3 * 9.81);
}

}  // namespace
}  // namespace mpcb::sim

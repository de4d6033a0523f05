// The two cases DESIGN.md names for safety distances, and what one circle per vehicle would do.
#include <algorithm>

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

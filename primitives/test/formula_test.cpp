// Table I, term by term: each primitive's stage cost, terminal cost and constraint rows equal the
// formulas (written again here, independently of the library) at sample points, with parameters
// set by name to values other than their defaults.
#include <algorithm>
#include <array>
#include <random>

#include "primitives/test/test_util.hpp"

namespace mpcb::primitives {
namespace {

using testing::DefaultEgoCircles;
using testing::sq;
using testing::Stage;
using testing::Vec;

constexpr double kTol = 1e-10;
/// Distances are smoothed as sqrt(d² + ε²), ε = 1 cm: within ε²/(2d) of Table I's distance d.
double dist_tol(double d) { return 0.5e-4 / d + 1e-12; }

/// Random sample states around a driving state, and a constant curvature κ on the whole line.
class Samples {
 public:
  explicit Samples(unsigned seed) : rng_(seed) {}
  double in(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  void ego(Stage& s) {
    s.ego(ego::kX) = in(10.0, 40.0);
    s.ego(ego::kY) = in(-1.5, 1.5);
    s.ego(ego::kTheta) = in(-0.3, 0.3);
    s.ego(ego::kV) = in(0.5, 20.0);
    s.ego(ego::kA) = in(-3.0, 2.0);
    s.ego(ego::kDelta) = in(-0.4, 0.4);
    s.ego(ego::kVy) = in(-0.5, 0.5);
    s.ego(ego::kR) = in(-0.5, 0.5);
    s.u(input::kDdelta) = in(-1.0, 1.0);
    s.u(input::kDa) = in(-5.0, 5.0);
  }

 private:
  std::mt19937 rng_;
};

void set_constant_curvature(Stage& s, double kappa) {
  CurvatureProfile profile{{0.0}, {kappa}};
  set_curvature(s.problem, curvature_slots(s.problem), profile);
}

/// θ̇ = r − κ ṡ with ṡ = (v cosθ − vy sinθ)/(1 − κ y), for constant κ.
double theta_dot(Stage& s, double kappa) {
  const double th = s.ego(ego::kTheta);
  const double sdot = (s.ego(ego::kV) * std::cos(th) - s.ego(ego::kVy) * std::sin(th)) /
                      (1.0 - kappa * s.ego(ego::kY));
  return s.ego(ego::kR) - kappa * sdot;
}

/// LC's gated distance row (lateral.cpp): γ = a + (1 − a)·σ((3.0 − |y − y_ref|) / 0.25),
/// a = σ((x_pv − x) / 1 m); g = (2γ − 1) − |x − x_pv| / d_safe, |·| smoothed by ε = 1 cm.
double lc_row(double y, double x, double x_pv, double y_ref, double d_safe) {
  const auto logistic = [](double z) { return 1.0 / (1.0 + std::exp(-z)); };
  const double in_lane = logistic((3.0 - std::sqrt(sq(y - y_ref) + sq(0.01))) / 0.25);
  const double ahead = logistic(x_pv - x);
  const double gate = ahead + (1.0 - ahead) * in_lane;
  return (2.0 * gate - 1.0) - std::sqrt(sq(x - x_pv) + sq(0.01)) / d_safe;
}

/// ẏ = v sinθ + vy cosθ, the lateral speed in the Frenet frame.
double y_dot(Stage& s) {
  const double th = s.ego(ego::kTheta);
  return s.ego(ego::kV) * std::sin(th) + s.ego(ego::kVy) * std::cos(th);
}

/// The lateral primitives penalise θ + atan(l_r κ) and δ − atan(L κ): the heading and steering of
/// a steady turn along the curvature are free.
double theta_off_curvature(Stage& s, const Config& cfg, double kappa) {
  return s.ego(ego::kTheta) + std::atan(cfg.vehicle.l_r * kappa);
}
double delta_off_curvature(Stage& s, const Config& cfg, double kappa) {
  return s.ego(ego::kDelta) - std::atan(cfg.vehicle.wheelbase * kappa);
}

/// The lateral offsets of the ego footprint's corners (o, ±w/2), o ∈ {cg_to_front, −cg_to_rear},
/// rotated by θ: the lowest and highest of the four, and the lower / upper corner of the front
/// (index 0) and rear (1) edge, which the rows bound.
struct FootprintSpan {
  double low_exact = 1e300, high_exact = -1e300;  ///< min / max over the four corners
  std::array<double, 2> low{}, high{};
};
FootprintSpan footprint_span(const VehicleConfig& v, double y, double th, double kappa = 0.0) {
  FootprintSpan f;
  const std::array<double, 2> o = {v.cg_to_front(), -v.cg_to_rear()};
  // The corner's Frenet offset, the path bending under it (lateral.cpp; 1 − κe stays above 0.1 here).
  const auto offset = [&](double along, double across) {
    const double e = y + along * std::sin(th) + across * std::cos(th);
    const double l = along * std::cos(th) - across * std::sin(th);
    return e - kappa * sq(l) / (2.0 * (1.0 - kappa * e));
  };
  for (std::size_t i = 0; i < 2; ++i) {
    for (const double side : {0.5 * v.width, -0.5 * v.width}) {
      const double yc = offset(o[i], side);
      f.low_exact = std::min(f.low_exact, yc);
      f.high_exact = std::max(f.high_exact, yc);
    }
    f.low[i] = offset(o[i], -0.5 * v.width);
    f.high[i] = offset(o[i], 0.5 * v.width);
  }
  return f;
}

/// g[0..3] of a lateral primitive: y_min − low(front), y_min − low(rear), high(front) − y_max,
/// high(rear) − y_max.
void expect_footprint_rows(const Vec& g, const FootprintSpan& f, double y_min, double y_max) {
  EXPECT_NEAR(g[0], y_min - f.low[0], kTol);
  EXPECT_NEAR(g[1], y_min - f.low[1], kTol);
  EXPECT_NEAR(g[2], f.high[0] - y_max, kTol);
  EXPECT_NEAR(g[3], f.high[1] - y_max, kTol);
}

/// Sets every named parameter of member `name` to a random value in [lo, hi].
void randomize(Stage& s, Samples& r, const std::string& name, const std::vector<std::string>& params,
               double lo = 0.2, double hi = 3.0) {
  for (const auto& p : params) s.set_param(name + "." + p, r.in(lo, hi));
}

double terminal_cost(const Stage& s) {
  return s.problem.terminal_cost(s.z.data());  // x is the first nx entries of z
}

// --- lateral ------------------------------------------------------------------------------

TEST(TableI, LaneKeepCostAndBoundsAreTableFormulas) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_lk(cfg, 0.0));
  Samples r(1);
  const double kappa = 0.05;
  set_constant_curvature(s, kappa);
  randomize(s, r, "LK", {"q_y", "q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot", "terminal_weight"});
  s.set_param("LK.y_ref", 0.7);
  s.set_param("LK.y_min", -1.2);
  s.set_param("LK.y_max", 2.3);
  s.set_param("LK.delta_min", -0.5);
  s.set_param("LK.delta_max", 0.45);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    const double y = s.ego(ego::kY), th = s.ego(ego::kTheta), d = s.ego(ego::kDelta);
    const double state = s.param("LK.q_y") * sq(y - 0.7) + s.param("LK.q_y_dot") * sq(y_dot(s)) +
                         s.param("LK.q_theta") * sq(theta_off_curvature(s, cfg, kappa)) +
                         s.param("LK.q_theta_dot") * sq(theta_dot(s, kappa)) +
                         s.param("LK.q_delta") * sq(delta_off_curvature(s, cfg, kappa));
    EXPECT_NEAR(s.cost("LK"), state + s.param("LK.q_delta_dot") * sq(s.u(input::kDdelta)), kTol);
    EXPECT_NEAR(terminal_cost(s), s.param("LK.terminal_weight") * state, kTol);
    const Vec g = s.g("LK");
    ASSERT_EQ(g.size(), 6u);
    expect_footprint_rows(g, footprint_span(cfg.vehicle, y, th, kappa), -1.2, 2.3);
    EXPECT_NEAR(g[4], -0.5 - d, kTol);
    EXPECT_NEAR(g[5], d - 0.45, kTol);
  }
}

TEST(TableI, LateralBoundsKeepEveryFootprintCornerOnTheRoad) {
  Config cfg;
  cfg.vehicle.front_overhang = 1.3;  // CG off the footprint centre: c = (o_f − o_r)/2 ≠ 0
  const VehicleConfig& v = cfg.vehicle;
  for (const bool lc : {false, true}) {
    Stage s(make_kbm(cfg) + (lc ? make_lc(cfg, 3.5) : make_lk(cfg, 0.0)), cfg);
    const std::string n = lc ? "LC" : "LK";
    s.set_param(n + ".y_min", -1.75);
    s.set_param(n + ".y_max", 5.25);
    // θ = 0: the centre half a width inside the road edges, as before the footprint rows.
    s.ego(ego::kY) = 0.3;
    s.ego(ego::kTheta) = 0.0;
    Vec g = s.g(n);
    ASSERT_EQ(g.size(), 6u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_DOUBLE_EQ(g[i], -1.75 - (0.3 - 0.5 * v.width));
      EXPECT_DOUBLE_EQ(g[2 + i], 0.3 + 0.5 * v.width - 5.25);
    }
    for (const double th : {0.4, -0.4, 0.05, -1.2, 1e-4}) {
      s.ego(ego::kTheta) = th;
      g = s.g(n);
      const FootprintSpan f = footprint_span(v, 0.3, th);
      expect_footprint_rows(g, f, -1.75, 5.25);
      // The rows bound all four corners: the largest row per side is the outermost corner's.
      EXPECT_NEAR(std::max(g[0], g[1]), -1.75 - f.low_exact, kTol) << th;
      EXPECT_NEAR(std::max(g[2], g[3]), f.high_exact - 5.25, kTol) << th;
    }
    // At θ = 0.4 the front corner is 1.8 m beside the centre (o_f = 2.5 m), so a centre
    // 0.5 m inside the upper edge violates the front upper row by ≈ 1.3 m.
    s.ego(ego::kY) = 4.75;
    s.ego(ego::kTheta) = 0.4;
    g = s.g(n);
    EXPECT_GT(g[2], 1.2);
    EXPECT_LT(g[3], 0.0);
    EXPECT_LT(std::max(g[0], g[1]), 0.0);
  }
}

TEST(TableI, LaneKeepDefaultsComeFromTheConfiguration) {
  Config cfg;
  cfg.lk.q_y = 3.25;
  cfg.limits.delta_max = 0.55;
  cfg.cost.terminal_scale = 10.0;
  Stage s(make_kbm(cfg) + make_lk(cfg, -0.5), cfg);
  EXPECT_EQ(s.param("LK.q_y"), 3.25);
  EXPECT_EQ(s.param("LK.delta_max"), 0.55);
  EXPECT_EQ(s.param("LK.y_ref"), -0.5);
  EXPECT_DOUBLE_EQ(s.param("LK.terminal_weight"), 10.0 * cfg.horizon.dt);
  EXPECT_EQ(s.param("KBM.lag_time"), cfg.kbm.lag_time);
}

/// Table I's Avoid has no lateral reference: its y_ref term has weight q_y = 0 unless the builder
/// chooses a passing side (builder/gap_acceptance.hpp, AvoidPassSettings), which the last check
/// sets.
TEST(TableI, AvoidHasNoLateralReferenceAndKeepsEveryEgoCircleClear) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_avoid(cfg, 35.0, 0.5));
  EXPECT_EQ(s.param("Avoid.q_y"), 0.0);
  Samples r(2);
  const double kappa = -0.02;
  set_constant_curvature(s, kappa);
  randomize(s, r, "Avoid", {"q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot"});
  s.set_param("Avoid.x_o", 30.0);
  s.set_param("Avoid.y_o", -0.4);
  s.set_param("Avoid.obstacle_size", 2.0);
  s.set_param("Avoid.margin", 0.3);
  const DefaultEgoCircles circles;
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    const double x = s.ego(ego::kX), y = s.ego(ego::kY), th = s.ego(ego::kTheta);
    const double d = s.ego(ego::kDelta);
    EXPECT_NEAR(s.cost("Avoid"),
                s.param("Avoid.q_y_dot") * sq(y_dot(s)) + s.param("Avoid.q_theta") * sq(theta_off_curvature(s, cfg, kappa)) +
                    s.param("Avoid.q_theta_dot") * sq(theta_dot(s, kappa)) +
                    s.param("Avoid.q_delta") * sq(delta_off_curvature(s, cfg, kappa)) +
                    s.param("Avoid.q_delta_dot") * sq(s.u(input::kDdelta)),
                kTol);
    const Vec g = s.g("Avoid");
    ASSERT_EQ(g.size(), 6u + 3u);
    expect_footprint_rows(g, footprint_span(cfg.vehicle, y, th, kappa), cfg.limits.y_min, cfg.limits.y_max);
    EXPECT_NEAR(g[4], cfg.limits.delta_min - d, kTol);
    const double d_safe = circles.radius + 2.0 / std::sqrt(2.0) + 0.3;
    for (int i = 0; i < 3; ++i) {
      const double cx = x + circles.offsets[i] * std::cos(th);
      const double cy = y + circles.offsets[i] * std::sin(th);
      const double dist = std::hypot(cx - 30.0, cy + 0.4);
      EXPECT_NEAR(g[6 + static_cast<std::size_t>(i)], d_safe - dist, dist_tol(dist))
          << "circle " << i;
    }
  }
  // A passing side: its lane centre with weight q_y, on top of the rest.
  const double without = s.cost("Avoid");
  s.set_param("Avoid.q_y", 0.3);
  s.set_param("Avoid.y_ref", 3.5);
  EXPECT_NEAR(s.cost("Avoid") - without, 0.3 * sq(s.ego(ego::kY) - 3.5), kTol);
}

TEST(TableI, LaneChangeTracksYRefAndKeepsDistanceToTheTargetVehicle) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_lc(cfg, 3.5, "pv/7") + make_pv(cfg, 7));
  Samples r(3);
  const double kappa = 0.01;
  set_constant_curvature(s, kappa);
  randomize(s, r, "LC", {"q_y", "q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot"});
  s.set_param("LC.d_safe", 12.0);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    s.at("pv/7.x") = s.ego(ego::kX) + r.in(-20.0, 20.0);
    s.at("pv/7.y") = 3.5;
    const double y = s.ego(ego::kY), th = s.ego(ego::kTheta);
    EXPECT_NEAR(s.cost("LC"),
                s.param("LC.q_y") * sq(y - 3.5) + s.param("LC.q_y_dot") * sq(y_dot(s)) +
                    s.param("LC.q_theta") * sq(theta_off_curvature(s, cfg, kappa)) +
                    s.param("LC.q_theta_dot") * sq(theta_dot(s, kappa)) +
                    s.param("LC.q_delta") * sq(delta_off_curvature(s, cfg, kappa)) +
                    s.param("LC.q_delta_dot") * sq(s.u(input::kDdelta)),
                kTol);
    const Vec g = s.g("LC");
    ASSERT_EQ(g.size(), 7u);
    expect_footprint_rows(g, footprint_span(cfg.vehicle, y, th, kappa), cfg.limits.y_min, cfg.limits.y_max);
    const double dist = std::abs(s.ego(ego::kX) - s.at("pv/7.x"));
    // Row scaled by d_safe and gated (docs/primitives.md): Table I's where the ego enters the
    // target lane or the vehicle is ahead; inactive beside a vehicle that is behind.
    EXPECT_NEAR(g[6], lc_row(y, s.ego(ego::kX), s.at("pv/7.x"), 3.5, 12.0), dist_tol(dist) / 12.0);
  }
  s.at(ego::var(ego::kTheta)) = 0.0;
  // In the target lane: Table I's (d_safe − |Δx|) / d_safe, ahead or behind.
  s.at(ego::var(ego::kY)) = 3.5;
  for (double dx : {4.0, -4.0}) {
    s.at("pv/7.x") = s.ego(ego::kX) + dx;
    EXPECT_NEAR(s.g("LC")[6], (12.0 - 4.0) / 12.0, 1e-3) << dx;
  }
  // One lane away: a vehicle behind does not hold the ego back (it passes, then the ego merges);
  // a vehicle ahead keeps Table I's row.
  s.at(ego::var(ego::kY)) = 0.0;
  s.at("pv/7.x") = s.ego(ego::kX) - 4.0;
  EXPECT_LT(s.g("LC")[6], -0.9);
  s.at("pv/7.x") = s.ego(ego::kX) + 4.0;
  EXPECT_GT(s.g("LC")[6], 0.5);
  // Without a target vehicle there is no distance row.
  Stage alone(make_kbm(cfg) + make_lc(cfg, 3.5));
  EXPECT_EQ(alone.g("LC").size(), 6u);
}

TEST(TableI, LateralBoundsOnATightTurnCoverTheCornersExactFrenetOffset) {
  // TI's right turn: radius 5.25 m, the CG on the path with the steady-turn heading θ = 0.28.
  const Config cfg;
  Stage s(make_kbm(cfg) + make_lk(cfg, 0.0));
  const double radius = 5.25, kappa = -1.0 / radius;
  set_constant_curvature(s, kappa);
  s.set_param("LK.y_min", -1.75);
  s.set_param("LK.y_max", 1.75);
  const VehicleConfig& v = cfg.vehicle;
  for (const double th : {0.28, 0.1, 0.0}) {
    s.ego(ego::kY) = 0.09;
    s.ego(ego::kTheta) = th;
    const Vec g = s.g("LK");
    // Exact: the front outer corner in the path's local frame (tangent, left normal), the turn's
    // centre at (0, −R); its Frenet offset is its distance from the centre minus R.
    const double l = v.cg_to_front() * std::cos(th) - 0.5 * v.width * std::sin(th);
    const double e = 0.09 + v.cg_to_front() * std::sin(th) + 0.5 * v.width * std::cos(th);
    const double exact = std::hypot(l, e + radius) - radius;
    const double row = g[2] + 1.75;  // the row's estimate of that offset
    EXPECT_GE(row, exact - 1e-3) << th;     // never optimistic
    EXPECT_LE(row, exact + 0.05) << th;     // and close
  }
}

// --- longitudinal -------------------------------------------------------------------------

TEST(TableI, ConstantSpeedCostAndAccelerationBounds) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_cs(cfg, 12.0));
  Samples r(4);
  randomize(s, r, "CS", {"q_v", "q_a", "q_jerk", "terminal_weight"});
  s.set_param("CS.a_min", -6.0);
  s.set_param("CS.a_max", 2.5);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    const double v = s.ego(ego::kV), a = s.ego(ego::kA);
    const double state = s.param("CS.q_v") * sq(v - 12.0) + s.param("CS.q_a") * sq(a);
    EXPECT_NEAR(s.cost("CS"), state + s.param("CS.q_jerk") * sq(s.u(input::kDa)), kTol);
    EXPECT_NEAR(terminal_cost(s), s.param("CS.terminal_weight") * state, kTol);
    const Vec g = s.g("CS");
    ASSERT_EQ(g.size(), 4u);
    EXPECT_NEAR(g[0], -6.0 - a, kTol);
    EXPECT_NEAR(g[1], a - 2.5, kTol);
  }
}

TEST(TableI, TheFrictionCircleBoundsSteeringAndBrakingTogether) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_cs(cfg, 20.0));
  EXPECT_NEAR(s.param("CS.grip"), cfg.limits.grip_use * 9.81, 1e-12);  // μ̂ = 1 until the builder writes it
  s.set_param("CS.grip", 6.0);
  const double L = cfg.vehicle.wheelbase, v = 20.0;
  s.ego(ego::kV) = v;
  // g = ±tan δ − L √(a_grip² − a²) / (v² + 4): the steering angle the circle leaves.
  const auto bound = [&](double a) { return L * std::sqrt(36.0 - a * a) / (v * v + 4.0); };
  // Lateral 4 m/s² (tan δ = 4 L / v²) with braking at 4 m/s²: inside (√32 < 6).
  s.ego(ego::kDelta) = std::atan(4.0 * L / (v * v));
  s.ego(ego::kA) = -4.0;
  Vec g = s.g("CS");
  ASSERT_EQ(g.size(), 4u);
  EXPECT_NEAR(g[2], std::tan(s.ego(ego::kDelta)) - bound(-4.0), 1e-6);
  EXPECT_NEAR(g[3], -std::tan(s.ego(ego::kDelta)) - bound(-4.0), 1e-6);
  EXPECT_LT(g[2], 0.0);
  // The same swerve braking at 5 m/s²: outside (√41 > 6), though each alone is within 6.
  s.ego(ego::kA) = -5.0;
  EXPECT_GT(s.g("CS")[2], 0.0);
  // Steering the other way: the other row.
  s.ego(ego::kDelta) = -s.ego(ego::kDelta);
  EXPECT_GT(s.g("CS")[3], 0.0);
  EXPECT_LT(s.g("CS")[2], 0.0);
  // Braking at the limit still leaves a floor of (0.3 a_grip)² of cornering: straight ahead is
  // inside.
  s.ego(ego::kDelta) = 0.0;
  s.ego(ego::kA) = -6.0;
  EXPECT_LT(s.g("CS")[2], 0.0);
  // Standing, any steering angle is inside.
  s.ego(ego::kV) = 0.0;
  s.ego(ego::kDelta) = cfg.limits.delta_max;
  EXPECT_LT(s.g("CS")[2], 0.0);
}

TEST(TableI, AdaptiveCruiseKeepsTheGapToTheLeadAhead) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_acc(cfg, 3, 25.0) + make_pv(cfg, 3));
  EXPECT_EQ(s.param("ACC.d_acc"), 25.0);
  Samples r(5);
  randomize(s, r, "ACC", {"q_gap", "q_a", "q_jerk"});
  s.set_param("ACC.d_safe", 6.0);
  s.set_param("ACC.lead_length", 5.0);
  // Bumper gap: x_pv − x − (CG to front bumper, 2.25 m) − lead_length / 2.
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    const double x = s.ego(ego::kX), a = s.ego(ego::kA);
    const double x_pv = x + r.in(5.0, 50.0);
    s.at("pv/3.x") = x_pv;
    const double gap = x_pv - x - 2.25 - 2.5;
    EXPECT_NEAR(s.cost("ACC"),
                s.param("ACC.q_gap") * sq(gap - 25.0) + s.param("ACC.q_a") * sq(a) +
                    s.param("ACC.q_jerk") * sq(s.u(input::kDa)),
                kTol);
    const Vec g = s.g("ACC");
    ASSERT_EQ(g.size(), 5u);  // the acceleration bounds, the friction circle (2), the lead distance
    EXPECT_NEAR(g[0], cfg.limits.a_min - a, kTol);
    EXPECT_NEAR(g[1], a - cfg.limits.a_max, kTol);
    EXPECT_NEAR(g[4], 6.0 - gap, kTol);
  }
  // Default d_acc from the configuration.
  Stage d(make_kbm(cfg) + make_acc(cfg, 3) + make_pv(cfg, 3));
  EXPECT_EQ(d.param("ACC.d_acc"), cfg.acc.d_acc);
}

TEST(TableI, StopAimsBeforeTheLineAndNeverPassesIt) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_stop(cfg, 130.0));
  Samples r(6);
  randomize(s, r, "Stop", {"q_x", "q_v", "q_a", "q_jerk", "terminal_weight"});
  s.set_param("Stop.target_gap", 0.6);
  s.set_param("Stop.d_safe", 0.2);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    s.ego(ego::kX) = r.in(100.0, 135.0);
    const double x = s.ego(ego::kX), v = s.ego(ego::kV), a = s.ego(ego::kA);
    const double front = x + 2.25;
    const double state = s.param("Stop.q_x") * sq(front - (130.0 - 0.6)) +
                         s.param("Stop.q_v") * sq(v) + s.param("Stop.q_a") * sq(a);
    EXPECT_NEAR(s.cost("Stop"), state + s.param("Stop.q_jerk") * sq(s.u(input::kDa)), kTol);
    EXPECT_NEAR(terminal_cost(s), s.param("Stop.terminal_weight") * state, kTol);
    const Vec g = s.g("Stop");
    ASSERT_EQ(g.size(), 5u);
    EXPECT_NEAR(g[4], front - (130.0 - 0.2), kTol);
  }
}

// --- safety -------------------------------------------------------------------------------

TEST(TableI, PedestrianBlockConstraintAndSpeedCost) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_ped(cfg, 2));
  Samples r(7);
  s.set_param("PED(2).radius", 0.4);
  s.set_param("PED(2).margin", 0.8);
  s.set_param("PED(2).q_speed", 0.7);
  const DefaultEgoCircles circles;
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    const double x = s.ego(ego::kX), y = s.ego(ego::kY), th = s.ego(ego::kTheta);
    const double xp = x + r.in(-10.0, 10.0), yp = r.in(-4.0, 4.0);
    s.at("ped/2.x") = xp;
    s.at("ped/2.y") = yp;
    s.at("ped/2.vx") = r.in(-1.0, 1.0);
    s.at("ped/2.vy") = r.in(-1.0, 1.0);
    // f_ped = [vx, vy, 0, 0]
    const Vec f = s.f();
    const int off = s.problem.index_of("ped/2.x");
    EXPECT_EQ(f[static_cast<std::size_t>(off)], s.at("ped/2.vx"));
    EXPECT_EQ(f[static_cast<std::size_t>(off + 1)], s.at("ped/2.vy"));
    EXPECT_EQ(f[static_cast<std::size_t>(off + 2)], 0.0);
    EXPECT_EQ(f[static_cast<std::size_t>(off + 3)], 0.0);
    // g: d_safe^ped − distance per ego circle, d_safe^ped = r_ego + radius + margin.
    const Vec g = s.g("PED(2)");
    ASSERT_EQ(g.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const double cx = x + circles.offsets[i] * std::cos(th);
      const double cy = y + circles.offsets[i] * std::sin(th);
      const double dist = std::hypot(cx - xp, cy - yp);
      EXPECT_NEAR(g[static_cast<std::size_t>(i)], circles.radius + 0.4 + 0.8 - dist, dist_tol(dist));
    }
    // J = {‖v‖²}_Q_ped, faded with distance: q v² σ((range − d)/width).
    const double d = std::hypot(x - xp, y - yp);
    const double fade = 1.0 / (1.0 + std::exp(-(cfg.ped.speed.range - d) / cfg.ped.speed.width));
    const double expected = 0.7 * sq(s.ego(ego::kV)) * fade;
    EXPECT_NEAR(s.cost("PED(2)"), expected, 1e-6 * expected);  // d smoothed as above
  }
  // Near, the weight is (almost) Table I's; far, it fades out.
  s.at("ped/2.x") = s.ego(ego::kX) + 2.0;
  s.at("ped/2.y") = s.ego(ego::kY);
  EXPECT_NEAR(s.cost("PED(2)"), 0.7 * sq(s.ego(ego::kV)), 0.02 * 0.7 * sq(s.ego(ego::kV)));
  s.at("ped/2.x") = s.ego(ego::kX) + 60.0;
  EXPECT_LT(s.cost("PED(2)"), 1e-5 * sq(s.ego(ego::kV)));
}

/// The circle-pair constraint of PV and CV written out: 3 × 3 rows, ego circle major.
void expect_vehicle_rows(Stage& s, const std::string& name, const std::string& block, double heading,
                         double length, double width, double margin) {
  const DefaultEgoCircles ego_c;
  const double x = s.ego(ego::kX), y = s.ego(ego::kY), th = s.ego(ego::kTheta);
  const double xo = s.at(block + ".x"), yo = s.at(block + ".y");
  const double r_other = std::sqrt(sq(length / 6.0) + sq(width / 2.0));
  const Vec g = s.g(name);
  ASSERT_EQ(g.size(), 9u);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double oj = -length / 2.0 + (j + 0.5) * length / 3.0;
      const double ex = x + ego_c.offsets[i] * std::cos(th), ey = y + ego_c.offsets[i] * std::sin(th);
      const double ox = xo + oj * std::cos(heading), oy = yo + oj * std::sin(heading);
      const double dist = std::hypot(ex - ox, ey - oy);
      EXPECT_NEAR(g[static_cast<std::size_t>(3 * i + j)], ego_c.radius + r_other + margin - dist,
                  dist_tol(dist))
          << name << " pair " << i << "," << j;
    }
  }
}

TEST(TableI, ParallelVehicleCirclePairsAndNoCost) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_pv(cfg, 4));
  Samples r(8);
  s.set_param("PV(4).heading", 0.1);
  s.set_param("PV(4).length", 5.0);
  s.set_param("PV(4).width", 2.0);
  s.set_param("PV(4).margin", 0.4);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    s.at("pv/4.x") = s.ego(ego::kX) + r.in(-15.0, 15.0);
    s.at("pv/4.y") = r.in(-4.0, 4.0);
    expect_vehicle_rows(s, "PV(4)", "pv/4", 0.1, 5.0, 2.0, 0.4);
    EXPECT_EQ(s.cost("PV(4)"), 0.0);
  }
}

TEST(TableI, CrossingVehicleGoesStraightInTheWorldWhileThePathTurns) {
  // A right turn of radius 5.25 m (TI): the path p(s) = C + (1/κ)(sin κs, −cos κs), C = (0, 1/κ),
  // heading κs; (s, d) lies at p(s) + d n(s). The CV block, integrated (RK4, 1 ms) for 1.5 s from
  // (s, d, φ, v) = (2, 4, −2.0, 9), must stay on the world line through its start.
  const Config cfg;
  Stage s(make_kbm(cfg) + make_cv(cfg, 1));
  const double kappa = -1.0 / 5.25;
  set_constant_curvature(s, kappa);
  const auto world = [&](double sv, double dv) {
    const double r = 1.0 / kappa - dv;
    return std::array<double, 2>{r * std::sin(kappa * sv), 1.0 / kappa - r * std::cos(kappa * sv)};
  };
  std::array<double, 4> x = {2.0, 4.0, -2.0, 9.0};
  const std::array<double, 2> w0 = world(x[0], x[1]);
  const double heading = kappa * x[0] + x[2];
  const int off = s.problem.index_of("cv/1.x");
  const auto rate = [&](const std::array<double, 4>& at) {
    for (int i = 0; i < 4; ++i) s.z[static_cast<std::size_t>(off + i)] = at[static_cast<std::size_t>(i)];
    const Vec f = s.f();
    return std::array<double, 4>{f[static_cast<std::size_t>(off)], f[static_cast<std::size_t>(off + 1)],
                                 f[static_cast<std::size_t>(off + 2)], f[static_cast<std::size_t>(off + 3)]};
  };
  const double h = 1e-3;
  for (int k = 0; k < 1500; ++k) {
    const auto add = [&](const std::array<double, 4>& a, const std::array<double, 4>& b, double c) {
      std::array<double, 4> out{};
      for (std::size_t i = 0; i < 4; ++i) out[i] = a[i] + c * b[i];
      return out;
    };
    const auto k1 = rate(x), k2 = rate(add(x, k1, h / 2)), k3 = rate(add(x, k2, h / 2)), k4 = rate(add(x, k3, h));
    for (std::size_t i = 0; i < 4; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const std::array<double, 2> w = world(x[0], x[1]);
  EXPECT_NEAR(w[0], w0[0] + 9.0 * 1.5 * std::cos(heading), 1e-3);
  EXPECT_NEAR(w[1], w0[1] + 9.0 * 1.5 * std::sin(heading), 1e-3);
  EXPECT_NEAR(kappa * x[0] + x[2], heading, 1e-6);
  EXPECT_EQ(x[3], 9.0);
}

TEST(TableI, CrossingVehicleCirclePairsAndSpeedCost) {
  const Config cfg;
  Stage s(make_kbm(cfg) + make_cv(cfg, 1));
  Samples r(9);
  s.at("cv/1.heading") = -1.5;
  s.set_param("CV(1).q_speed", 1.3);
  for (int k = 0; k < 5; ++k) {
    r.ego(s);
    s.at("cv/1.x") = s.ego(ego::kX) + r.in(-15.0, 15.0);
    s.at("cv/1.y") = r.in(-8.0, 8.0);
    s.at("cv/1.speed") = 10.0;
    expect_vehicle_rows(s, "CV(1)", "cv/1", -1.5, cfg.cv.length, cfg.cv.width, cfg.cv.margin);
    const double d = std::hypot(s.ego(ego::kX) - s.at("cv/1.x"), s.ego(ego::kY) - s.at("cv/1.y"));
    const double fade = 1.0 / (1.0 + std::exp(-(cfg.cv.speed.range - d) / cfg.cv.speed.width));
    const double expected = 1.3 * sq(s.ego(ego::kV)) * fade;
    EXPECT_NEAR(s.cost("CV(1)"), expected, 1e-6 * expected);
  }
}

// --- ego dynamics -------------------------------------------------------------------------

TEST(TableI, EgoDynamicsBringTheEgoBlockAndNoCostOrConstraint) {
  const Config cfg;
  for (const ocp::Primitive& p : {make_kbm(cfg), make_dbm(cfg)}) {
    Stage s(p);
    ASSERT_EQ(s.problem.blocks().size(), 1u);
    EXPECT_EQ(s.problem.blocks()[0].name, "ego");
    const std::vector<std::string> expected = {"x", "y", "theta", "v", "a", "delta", "vy", "r"};
    EXPECT_EQ(s.problem.blocks()[0].variables, expected);
    EXPECT_EQ(s.problem.ng(), 0);
    EXPECT_EQ(s.problem.nh(), 0);
    testing::set_driving_state(s);
    EXPECT_EQ(s.problem.stage_cost(s.z.data()), 0.0);
  }
}

TEST(TableI, KinematicBicycleRowsAreTheTextbookModel) {
  const Config cfg;
  Stage s(make_kbm(cfg));
  const double kappa = 0.04;
  set_constant_curvature(s, kappa);
  testing::set_driving_state(s);
  const double y = s.ego(ego::kY), th = s.ego(ego::kTheta), v = s.ego(ego::kV);
  const double vy = s.ego(ego::kVy), r = s.ego(ego::kR), d = s.ego(ego::kDelta);
  const Vec f = s.f();
  const double sdot = (v * std::cos(th) - vy * std::sin(th)) / (1.0 - kappa * y);
  EXPECT_NEAR(f[ego::kX], sdot, kTol);
  EXPECT_NEAR(f[ego::kY], v * std::sin(th) + vy * std::cos(th), kTol);
  EXPECT_NEAR(f[ego::kTheta], r - kappa * sdot, kTol);
  EXPECT_EQ(f[ego::kV], s.ego(ego::kA));
  EXPECT_EQ(f[ego::kA], s.u(input::kDa));
  EXPECT_EQ(f[ego::kDelta], s.u(input::kDdelta));
  // β = atan(l_r tanδ / L): vy → v tanβ, r → v tanδ / L, lag τ.
  const double beta = std::atan(1.5 * std::tan(d) / 2.7);
  EXPECT_NEAR(f[ego::kVy], (v * std::tan(beta) - vy) / 0.05, 1e-9);
  EXPECT_NEAR(f[ego::kR], (v * std::tan(d) / 2.7 - r) / 0.05, 1e-9);
}

/// v̇ = a while driving; at a standstill braking holds the car (the plant does not reverse
/// either): v̇ = max(a, −v/τ), τ = 0.1 s, smoothed. Both models share the row.
TEST(TableI, BothModelsBrakeToAStandstillButDoNotReverse) {
  const Config cfg;
  for (const ocp::Primitive& model : {make_kbm(cfg), make_dbm(cfg)}) {
    SCOPED_TRACE(model.members()[0]->name);
    Stage s(model);
    testing::set_driving_state(s);
    const auto vdot = [&](double v, double a) {
      s.ego(ego::kV) = v;
      s.ego(ego::kA) = a;
      return s.f()[ego::kV];
    };
    EXPECT_EQ(vdot(10.0, -8.0), -8.0);  // driving: exactly a
    EXPECT_EQ(vdot(1.5, -3.0), -3.0);
    EXPECT_NEAR(vdot(0.0, -1.5), 0.0, 1e-9);  // standing on the brake
    EXPECT_NEAR(vdot(0.3, -8.0), -3.0, 1e-6);  // the last 0.3 m/s: −v/τ
    EXPECT_NEAR(vdot(0.0, 2.0), 2.0, 1e-9);  // pulling away
    EXPECT_GT(vdot(-0.05, -2.0), 0.0);  // a trial state below 0 returns to it
  }
}

TEST(TableI, DynamicBicycleRowsAreLinearTyreModel) {
  const Config cfg;
  Stage s(make_dbm(cfg));
  testing::set_driving_state(s);
  const double v = s.ego(ego::kV), vy = s.ego(ego::kVy), r = s.ego(ego::kR), d = s.ego(ego::kDelta);
  const Vec f = s.f();
  // v = 8 m/s is far above the 1 m/s floor: the floor is invisible.
  const double af = d - std::atan((vy + 1.2 * r) / v), ar = -std::atan((vy - 1.5 * r) / v);
  const double ff = 80000.0 * af, fr = 80000.0 * ar;
  EXPECT_NEAR(f[ego::kVy], (ff * std::cos(d) + fr) / 1500.0 - v * r, 1e-9);
  EXPECT_NEAR(f[ego::kR], (1.2 * ff * std::cos(d) - 1.5 * fr) / 2250.0, 1e-9);
}

}  // namespace
}  // namespace mpcb::primitives

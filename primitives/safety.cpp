// Safety primitives: PED, PV, CV (Table I, "Safety"). Each brings one agent's block and keeps
// the ego clear of it: PED and PV [x, y, vx, vy] at constant Frenet velocity, CV
// [x, y, heading, speed] going straight in the world (ego_state.hpp).
#include <array>
#include <type_traits>

#include "primitives/detail/ego_circles.hpp"
#include "primitives/detail/math.hpp"
#include "primitives/detail/vehicle_circle_rows.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

std::string safety_name(const char* kind, int id) {
  return std::string(kind) + "(" + std::to_string(id) + ")";
}

namespace {

using namespace detail;  // NOLINT: the smooth math of the terms

/// Brings the agent block with f = [vx, vy, 0, 0]. With `braking`, a vehicle's block whose
/// braking goes on to a standstill: f = [vx, vy, b vx / √(vx² + w²), 0], b ≤ 0 the parameter
/// "braking" (0: constant velocity), w = 0.5 m/s: the deceleration fades out as it stops, and
/// does not reverse it.
std::string add_agent_block(ocp::Primitive& p, const char* kind, int id, bool braking = false) {
  const std::string block = agent::block(kind, id);
  const int ib = braking ? p.add_parameter("braking", 0.0) : -1;
  constexpr double kStopWidth = 0.5;
  p.add_block(block, {agent::kNames.begin(), agent::kNames.end()},
              ocp::make_function<2, 4>([=](const auto* a, const double* q, auto* y) {
                y[0] = a[0];
                y[1] = a[1];
                // Most vehicles are not braking: their prediction costs what Table I's does.
                if (ib < 0 || q[ib] == 0.0) {
                  y[2] = 0.0 * a[0];
                } else {
                  y[2] = q[ib] * a[0] / sqrt(a[0] * a[0] + kStopWidth * kStopWidth);
                }
                y[3] = 0.0 * a[1];
              }),
              {block + ".vx", block + ".vy"});
  return block;
}

/// Brings the crossing-vehicle block (ego_state.hpp, namespace crossing) with its curvature block.
std::string add_crossing_block(ocp::Primitive& p, const Config& c, int id) {
  const std::string block = agent::block(kCvBlock, id);
  const int curv = add_curvature_parameters(p, c);
  p.add_block(block, {crossing::kNames.begin(), crossing::kNames.end()},
              ocp::make_function<4, 4>([=](const auto* a, const double* q, auto* y) {
                with_curvature(a[0], q + curv, [&](const auto& kappa) {
                  const auto s_dot = a[3] * cos(a[2]) / frenet_metric(kappa, a[1]);
                  y[0] = s_dot;
                  y[1] = a[3] * sin(a[2]);
                  y[2] = -kappa * s_dot;
                  y[3] = 0.0 * a[3];
                });
              }),
              {block + ".x", block + ".y", block + ".heading", block + ".speed"});
  return block;
}

/// Table I's {‖v‖²}_Q of PED and CV, faded out with the distance d between the ego's centre of
/// gravity and the agent: q · v² · σ((range − d) / width). Far agents do not slow the ego.
void add_speed_cost(ocp::Primitive& p, const SpeedCostConfig& s, const std::string& block) {
  const int iq = p.add_parameter("q_speed", s.q);
  const int irange = p.add_parameter("speed_range", s.range);
  const int iwidth = p.add_parameter("speed_width", s.width);
  p.add_stage_cost("speed", ocp::make_function<5, 1>([=](const auto* a, const double* q, auto* y) {
                     const auto d = distance(a[0] - a[3], a[1] - a[4]);
                     y[0] = q[iq] * square(a[2]) * logistic((q[irange] - d) / q[iwidth]);
                   }),
                   {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kV), block + ".x",
                    block + ".y"});
}

/// d_safe − ‖c_i − c_j‖ ≤ 0 for every pair of an ego circle i and a circle j of the other
/// vehicle (n_ego × n_other rows, i major), as one term "distance" (detail/vehicle_circle_rows.hpp:
/// forward AD, and the solver's barrier sums in the ego's pose written out). The other's circles lie
/// along its heading (a parameter, observed) and follow its length and width (parameters):
///   d_safe = r_ego + r_other + margin.
/// kHeadingState: the other's heading is its block's state `heading` (CV, a sixth argument);
/// otherwise the parameter `heading`, observed (PV: five arguments, the heading's sine and cosine
/// plain numbers).
template <bool kHeadingState>
void add_vehicle_circles(ocp::Primitive& p, const Config& c, const VehicleAgentConfig& v,
                         const std::string& block) {
  const int iheading = kHeadingState ? -1 : p.add_parameter("heading", 0.0);
  const int ilength = p.add_parameter("length", v.length);
  const int iwidth = p.add_parameter("width", v.width);
  const int imargin = p.add_parameter("margin", v.margin);
  const VehicleCircleGeometry geometry{ego_circles(c), iheading, ilength, iwidth, imargin};
  std::vector<std::string> args = {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta),
                                   block + ".x", block + ".y"};
  if (kHeadingState) args.push_back(block + ".heading");
  with_circle_count(geometry.ego.count, [&](auto ne) {
    with_circle_count(c.footprint.vehicle_circles, [&](auto no) {
      constexpr int kEgo = decltype(ne)::value, kOther = decltype(no)::value;
      p.add_inequality("distance", std::make_shared<VehicleCircleRows<kEgo, kOther, kHeadingState>>(geometry),
                       args);
    });
  });
}

}  // namespace

ocp::Primitive make_ped(const Config& config, int id) {
  ocp::Primitive p(safety_name(kPed, id));
  const std::string block = add_agent_block(p, kPedBlock, id);
  const int iradius = p.add_parameter("radius", config.ped.radius);
  const int imargin = p.add_parameter("margin", config.ped.margin);
  // d_safe^ped − ‖c_i − (x_ped, y_ped)‖ ≤ 0 per ego circle (one term, one row per circle);
  // d_safe^ped = r_ego + radius + margin.
  const EgoCircles ego = ego_circles(config);
  with_circle_count(ego.count, [&](auto ne) {
    constexpr int kEgo = decltype(ne)::value;
    p.add_inequality("distance",
                     ocp::make_function<5, kEgo>([=](const auto* a, const double* q, auto* y) {
                       const auto ct = cos(a[2]);
                       const auto st = sin(a[2]);
                       for (int i = 0; i < kEgo; ++i) {
                         const auto [ex, ey] = ego.centre(i, a[0], a[1], ct, st);
                         y[i] = ego.radius + q[iradius] + q[imargin] - distance(ex - a[3], ey - a[4]);
                       }
                     }),
                     {ego::var(ego::kX), ego::var(ego::kY), ego::var(ego::kTheta), block + ".x",
                      block + ".y"});
  });
  add_speed_cost(p, config.ped.speed, block);
  return p;
}

ocp::Primitive make_pv(const Config& config, int id) {
  ocp::Primitive p(safety_name(kPv, id));
  const std::string block = add_agent_block(p, kPvBlock, id, config.pv.predict_braking);
  add_vehicle_circles<false>(p, config, config.pv, block);
  return p;
}

ocp::Primitive make_cv(const Config& config, int id) {
  ocp::Primitive p(safety_name(kCv, id));
  const std::string block = add_crossing_block(p, config, id);
  add_vehicle_circles<true>(p, config, config.cv, block);
  add_speed_cost(p, config.cv.speed, block);
  return p;
}

}  // namespace mpcb::primitives

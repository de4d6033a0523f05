#pragma once
/// The eleven MPC primitives of the paper's Table I, in the Frenet frame of a reference line with
/// curvature κ(s). Each factory returns an atomic ocp::Primitive with its parameters set to the
/// configuration's defaults; references and observed values change per cycle on the closed
/// ocp::Problem through the parameter names listed here ("<primitive name>.<parameter>", e.g.
/// "LK.y_ref", "PV(7).heading"). The math, as implemented, is in docs/primitives.md.
///
/// Blocks: KBM and DBM bring "ego" (primitives/ego_state.hpp); PED and PV bring "ped/<id>",
/// "pv/<id>" = [x, y, vx, vy] with constant Frenet velocity (namespace agent); CV brings
/// "cv/<id>" = [x, y, heading, speed], a vehicle going straight at constant speed in the world
/// (namespace crossing; its dynamics read κ(s), so CV carries the curvature parameters). ACC
/// reads "pv/<lead>", LC reads its target vehicle's block: compose them with the PV primitive of
/// that vehicle.

#include <array>
#include <limits>
#include <optional>
#include <string>

#include "ocp/problem.hpp"
#include "primitives/config.hpp"
#include "primitives/curvature_profile.hpp"
#include "primitives/ego_state.hpp"

namespace mpcb::primitives {

// --- names ----------------------------------------------------------------------------------
inline constexpr const char* kKbm = "KBM";
inline constexpr const char* kDbm = "DBM";
inline constexpr const char* kLk = "LK";
inline constexpr const char* kAvoid = "Avoid";
inline constexpr const char* kLc = "LC";
inline constexpr const char* kCs = "CS";
inline constexpr const char* kAcc = "ACC";
inline constexpr const char* kStop = "Stop";
/// Safety primitives are named "<kind>(<id>)" and bring block "<block kind>/<id>".
inline constexpr const char* kPed = "PED";
inline constexpr const char* kPv = "PV";
inline constexpr const char* kCv = "CV";
inline constexpr const char* kPedBlock = "ped";
inline constexpr const char* kPvBlock = "pv";
inline constexpr const char* kCvBlock = "cv";
/// Exclusive groups (ocp::PrimitiveDefinition): a problem has one ego model, at most one lateral
/// and one longitudinal task.
inline constexpr const char* kEgoModelGroup = "ego dynamics";
inline constexpr const char* kLateralGroup = "lateral";
inline constexpr const char* kLongitudinalGroup = "longitudinal";
/// "PED(3)", "PV(7)", "CV(1)".
std::string safety_name(const char* kind, int id);

// --- ego dynamics ---------------------------------------------------------------------------
/// Kinematic bicycle. Brings "ego". Parameters: lag_time, and the curvature block
/// (kappa_width, s_1 … s_7, kappa_0 … kappa_7).
ocp::Primitive make_kbm(const Config& config);
/// Dynamic bicycle, linear tyres. Brings "ego". Parameters: speed_floor, speed_floor_width,
/// and the curvature block.
ocp::Primitive make_dbm(const Config& config);

// --- lateral --------------------------------------------------------------------------------
/// Lane keep on the lane whose centre is at lateral offset y_ref (0: the reference line itself,
/// Table I's ‖y‖²). Parameters: y_ref, y_min, y_max, delta_min, delta_max, q_y, q_theta,
/// q_theta_dot, q_delta, q_delta_dot, terminal_weight, and the curvature block.
ocp::Primitive make_lk(const Config& config, double y_ref = 0.0);
/// Avoid the square obstacle centred at (x_o, y_o), no lateral reference. Parameters: x_o, y_o,
/// obstacle_size, margin, the lateral bounds and weights of LK without y_ref and q_y, and the
/// curvature block.
ocp::Primitive make_avoid(const Config& config, double x_o, double y_o);
/// Lane change to y_ref; with target_block ("pv/7"), keep d_safe^lc from that vehicle along the
/// path. Parameters: those of LK, and d_safe when there is a target.
ocp::Primitive make_lc(const Config& config, double y_ref,
                       std::optional<std::string> target_block = std::nullopt);

// --- longitudinal ---------------------------------------------------------------------------
/// Constant speed. Parameters: v_ref, a_min, a_max, q_v, q_a, q_jerk, terminal_weight.
ocp::Primitive make_cs(const Config& config, double v_ref);
/// Adaptive cruise behind "pv/<lead_id>" at the gap d_acc (bumper to bumper; < 0: the
/// configuration's default). Parameters: d_acc, d_safe, lead_length, a_min, a_max, q_gap, q_a,
/// q_jerk, terminal_weight.
ocp::Primitive make_acc(const Config& config, int lead_id, double d_acc = -1.0);
/// Stop with the front bumper before the line at arc length x_stop. Parameters: x_stop,
/// target_gap, d_safe, a_min, a_max, q_x, q_v, q_a, q_jerk, terminal_weight.
ocp::Primitive make_stop(const Config& config, double x_stop);

// --- safety ---------------------------------------------------------------------------------
/// Pedestrian <id>: brings "ped/<id>". Parameters: radius, margin, q_speed, speed_range,
/// speed_width.
ocp::Primitive make_ped(const Config& config, int id);
/// Parallel vehicle <id>: brings "pv/<id>". Parameters: heading, length, width, margin.
ocp::Primitive make_pv(const Config& config, int id);
/// Crossing vehicle <id>: brings "cv/<id>". Parameters: length, width, margin, q_speed,
/// speed_range, speed_width, and the curvature block; no heading parameter (the heading is a
/// state of the block).
ocp::Primitive make_cv(const Config& config, int id);

// --- reference line curvature ---------------------------------------------------------------
/// Where the curvature blocks of a closed problem are: one per member that has one (the ego
/// dynamics and the lateral primitive). Found once per composed problem, used every cycle.
struct CurvatureSlots {
  static constexpr int kMaxMembers = 8;
  std::array<int, kMaxMembers> offsets{};  ///< parameter index of each block's "kappa_width"
  int count = 0;
};
CurvatureSlots curvature_slots(const ocp::Problem& problem);

/// Writes κ(s) into every curvature block of the problem: segments ending before s_from are
/// skipped; the next 8 are written (an empty profile is a straight line). Returns false when the
/// profile had more segments from s_from on than fit (the last one written then extends to
/// infinity). Throws std::invalid_argument if s_start and kappa differ in size or s_start does
/// not increase. Allocates nothing.
bool set_curvature(ocp::Problem& problem, const CurvatureSlots& slots,
                   const CurvatureProfile& profile,
                   double s_from = -std::numeric_limits<double>::infinity());
/// The same into one curvature block: `block` starts at its "kappa_width" parameter.
bool write_curvature(double* block, const CurvatureProfile& profile,
                     double s_from = -std::numeric_limits<double>::infinity());

/// Adds the curvature block (kCurvatureParameters parameters, a straight line, smoothing width
/// from the configuration) to a primitive and returns the index of its first parameter. For user
/// primitives whose terms need κ(s): evaluate it with detail::curvature(s, p + index).
int add_curvature_parameters(ocp::Primitive& primitive, const Config& config);

}  // namespace mpcb::primitives

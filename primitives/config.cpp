#include "primitives/config.hpp"

#include <array>
#include <cmath>

#include "config_io/strict_yaml.hpp"

namespace mpcb::primitives {

namespace {

using config_io::Fields;
using config_io::Rule;

constexpr std::array<std::string_view, 11> kPrimitiveSections = {
    "kbm", "dbm", "lk", "avoid", "lc", "cs", "acc", "stop", "ped", "pv", "cv"};

void speed_cost(Fields& parent, SpeedCostConfig& s) {
  parent.section("speed_cost", [&](Fields& c) {
    c.real("q", s.q, Rule::kNonNegative);
    c.real("range", s.range, Rule::kNonNegative);
    c.real("width", s.width, Rule::kPositive);
  });
}

void vehicle_agent(Fields& c, VehicleAgentConfig& v) {
  c.real("length", v.length, Rule::kPositive);
  c.real("width", v.width, Rule::kPositive);
  c.real("margin", v.margin, Rule::kNonNegative);
}

/// The weights of LK and LC (Avoid has no q_y).
template <class Lateral>
void lateral_weights(Fields& c, Lateral& l) {
  c.real("q_y_dot", l.q_y_dot, Rule::kNonNegative);
  c.real("q_theta", l.q_theta, Rule::kNonNegative);
  c.real("q_theta_dot", l.q_theta_dot, Rule::kNonNegative);
  c.real("q_delta", l.q_delta, Rule::kNonNegative);
  c.real("q_delta_dot", l.q_delta_dot, Rule::kNonNegative);
}

void primitive_sections(Fields& p, Config& c) {
  p.section("kbm", [&](Fields& s) { s.real("lag_time", c.kbm.lag_time, Rule::kPositive); });
  p.section("dbm", [&](Fields& s) {
    s.real("speed_floor", c.dbm.speed_floor, Rule::kPositive);
    s.real("speed_floor_width", c.dbm.speed_floor_width, Rule::kPositive);
  });
  p.section("lk", [&](Fields& s) {
    s.real("q_y", c.lk.q_y, Rule::kNonNegative);
    lateral_weights(s, c.lk);
  });
  p.section("avoid", [&](Fields& s) {
    lateral_weights(s, c.avoid);
    s.real("q_y_pass", c.avoid.q_y_pass, Rule::kNonNegative);
    s.real("obstacle_size", c.avoid.obstacle_size, Rule::kPositive);
    s.real("margin", c.avoid.margin, Rule::kNonNegative);
  });
  p.section("lc", [&](Fields& s) {
    s.real("q_y", c.lc.q_y, Rule::kNonNegative);
    lateral_weights(s, c.lc);
    s.real("d_safe", c.lc.d_safe, Rule::kPositive);
    s.real("gate_offset", c.lc.gate_offset, Rule::kPositive);
    s.real("gate_width", c.lc.gate_width, Rule::kPositive);
  });
  p.section("cs", [&](Fields& s) {
    s.real("q_v", c.cs.q_v, Rule::kNonNegative);
    s.real("q_a", c.cs.q_a, Rule::kNonNegative);
    s.real("q_jerk", c.cs.q_jerk, Rule::kNonNegative);
  });
  p.section("acc", [&](Fields& s) {
    s.real("q_gap", c.acc.q_gap, Rule::kNonNegative);
    s.real("q_a", c.acc.q_a, Rule::kNonNegative);
    s.real("q_jerk", c.acc.q_jerk, Rule::kNonNegative);
    s.real("d_acc", c.acc.d_acc, Rule::kNonNegative);
    s.real("d_safe", c.acc.d_safe, Rule::kNonNegative);
    s.real("lead_length", c.acc.lead_length, Rule::kPositive);
  });
  p.section("stop", [&](Fields& s) {
    s.real("q_x", c.stop.q_x, Rule::kNonNegative);
    s.real("q_v", c.stop.q_v, Rule::kNonNegative);
    s.real("q_a", c.stop.q_a, Rule::kNonNegative);
    s.real("q_jerk", c.stop.q_jerk, Rule::kNonNegative);
    s.real("target_gap", c.stop.target_gap, Rule::kNonNegative);
    s.real("d_safe", c.stop.d_safe, Rule::kNonNegative);
  });
  p.section("ped", [&](Fields& s) {
    s.real("radius", c.ped.radius, Rule::kPositive);
    s.real("margin", c.ped.margin, Rule::kNonNegative);
    speed_cost(s, c.ped.speed);
  });
  p.section("pv", [&](Fields& s) {
    vehicle_agent(s, c.pv);
    s.boolean("predict_braking", c.pv.predict_braking);
  });
  p.section("cv", [&](Fields& s) {
    vehicle_agent(s, c.cv);
    speed_cost(s, c.cv.speed);
  });
}

}  // namespace

void describe(Fields& f, Config& c) {
  f.section("horizon", [&](Fields& s) {
    // 10 000 stages take ≈ 30× the work of the default 300 per cycle: beyond them a run would
    // make no visible progress.
    s.integer("steps", c.horizon.steps, 1, 10000);
    s.real("dt", c.horizon.dt, Rule::kPositive);
  });
  f.section("vehicle", [&](Fields& s) {
    VehicleConfig& v = c.vehicle;
    s.real("length", v.length, Rule::kPositive);
    s.real("width", v.width, Rule::kPositive);
    s.real("wheelbase", v.wheelbase, Rule::kPositive);
    s.real("l_f", v.l_f, Rule::kPositive);
    s.real("l_r", v.l_r, Rule::kPositive);
    s.real("front_overhang", v.front_overhang, Rule::kNonNegative);
    s.real("rear_overhang", v.rear_overhang, Rule::kNonNegative);
    s.real("mass", v.mass, Rule::kPositive);
    s.real("yaw_inertia", v.yaw_inertia, Rule::kPositive);
    s.real("cornering_stiffness_front", v.cornering_stiffness_front, Rule::kPositive);
    s.real("cornering_stiffness_rear", v.cornering_stiffness_rear, Rule::kPositive);
    s.check(std::abs(v.l_f + v.l_r - v.wheelbase) <= 1e-9, "wheelbase", "must equal l_f + l_r");
    s.check(std::abs(v.cg_to_front() + v.cg_to_rear() - v.length) <= 1e-9, "length",
            "must equal l_f + l_r + front_overhang + rear_overhang");
  });
  f.section("limits", [&](Fields& s) {
    LimitsConfig& l = c.limits;
    s.real("delta_min", l.delta_min);
    s.real("delta_max", l.delta_max);
    s.real("ddelta_max", l.ddelta_max, Rule::kPositive);
    s.real("a_min", l.a_min);
    s.real("a_max", l.a_max);
    s.real("jerk_max", l.jerk_max, Rule::kPositive);
    s.real("grip_use", l.grip_use, Rule::kPositive);
    s.check(l.grip_use <= 1.0, "grip_use", "must be in (0, 1]");
    s.real("y_min", l.y_min);
    s.real("y_max", l.y_max);
    s.real("road_margin", l.road_margin, Rule::kNonNegative);
    s.check(l.delta_min < l.delta_max, "delta_max", "must be greater than delta_min");
    s.check(l.a_min < l.a_max, "a_max", "must be greater than a_min");
    s.check(l.y_min < l.y_max, "y_max", "must be greater than y_min");
  });
  f.section("reference_line", [&](Fields& s) {
    s.real("curvature_smoothing", c.reference_line.curvature_smoothing, Rule::kPositive);
  });
  f.section("footprint", [&](Fields& s) {
    s.integer("ego_circles", c.footprint.ego_circles, 1, 4);
    s.integer("vehicle_circles", c.footprint.vehicle_circles, 1, 4);
  });
  f.section("cost", [&](Fields& s) { s.real("terminal_scale", c.cost.terminal_scale, Rule::kNonNegative); });
  f.section("primitives", [&](Fields& p) { primitive_sections(p, c); }, "primitive");
}

bool Config::operator==(const Config& o) const {
  return horizon.steps == o.horizon.steps && horizon.dt == o.horizon.dt && vehicle == o.vehicle &&
         limits == o.limits && reference_line == o.reference_line && footprint == o.footprint &&
         cost == o.cost && kbm == o.kbm && dbm == o.dbm && lk == o.lk && avoid == o.avoid &&
         lc == o.lc && cs == o.cs && acc == o.acc && stop == o.stop && ped == o.ped &&
         pv == o.pv && cv == o.cv;
}

std::span<const std::string_view> known_primitive_sections() { return kPrimitiveSections; }

namespace {
Config read(const config_io::Document& doc) {
  Config c;
  c.source = doc.source();
  doc.read([&](Fields& f) { describe(f, c); }, /*whole=*/false);
  return c;
}
}  // namespace

Config parse_config(const std::string& yaml_text, const std::string& source) {
  return read(config_io::Document::parse(yaml_text, source));
}

Config load_config(const std::string& path) { return read(config_io::Document::load(path)); }

}  // namespace mpcb::primitives

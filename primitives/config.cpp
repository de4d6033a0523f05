#include "primitives/config.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

namespace mpcb::primitives {

namespace {

constexpr std::array<std::string_view, 11> kPrimitiveSections = {
    "kbm", "dbm", "lk", "avoid", "lc", "cs", "acc", "stop", "ped", "pv", "cv"};

enum class Rule { kAny, kNonNegative, kPositive };

[[noreturn]] void fail(const std::string& source, const YAML::Mark& mark, const std::string& key,
                       const std::string& what) {
  std::ostringstream os;
  os << "[mpcb::primitives::load_config] " << source;
  if (!mark.is_null()) os << ":" << mark.line + 1 << ":" << mark.column + 1;
  os << ": key '" << key << "': " << what;
  throw std::invalid_argument(os.str());
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    default: return "an undefined value";
  }
}

/// A map of the file at a dotted path; knows its allowed keys.
class Section {
 public:
  Section(std::string source, YAML::Node node, std::string path)
      : source_(std::move(source)), node_(std::move(node)), path_(std::move(path)) {}

  /// Fails unless the map's keys are all in `allowed`. `noun` names what a key is ("key",
  /// "primitive") in the message.
  void only(std::initializer_list<std::string_view> allowed, const char* noun = "key") const {
    only(std::span<const std::string_view>(allowed.begin(), allowed.size()), noun);
  }
  void only(std::span<const std::string_view> allowed, const char* noun) const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      bool known = false;
      for (std::string_view a : allowed) known = known || (a == k);
      if (!known) {
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(source_, it->first.Mark(), qualified(k),
             std::string("unknown ") + noun + " '" + k + "' in " +
                 (path_.empty() ? std::string("the top level") : "'" + path_ + "'") +
                 " (known: " + list + ")");
      }
    }
  }

  Section child(const char* key, std::initializer_list<std::string_view> allowed) const {
    return child(key, std::span<const std::string_view>(allowed.begin(), allowed.size()), "key");
  }
  Section child(const char* key, std::span<const std::string_view> allowed, const char* noun) const {
    const YAML::Node n = get(key);
    if (!n.IsMap()) fail(source_, n.Mark(), qualified(key), "expected a map, got " + kind_of(n));
    Section s(source_, n, qualified(key));
    s.only(allowed, noun);
    return s;
  }

  double real(const char* key, Rule rule = Rule::kAny) const {
    const YAML::Node n = get(key);
    double v = 0.0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(source_, n.Mark(), qualified(key), "expected a number, got " + kind_of(n));
    if (!std::isfinite(v)) fail(source_, n.Mark(), qualified(key), "must be finite");
    if (rule == Rule::kNonNegative && v < 0.0) {
      fail(source_, n.Mark(), qualified(key), "must be ≥ 0, got " + n.Scalar());
    }
    if (rule == Rule::kPositive && !(v > 0.0)) {
      fail(source_, n.Mark(), qualified(key), "must be > 0, got " + n.Scalar());
    }
    return v;
  }

  int integer(const char* key, int lo, int hi) const {
    const YAML::Node n = get(key);
    long long v = 0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<long long>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(source_, n.Mark(), qualified(key), "expected an integer, got " + kind_of(n));
    if (v < lo || v > hi) {
      fail(source_, n.Mark(), qualified(key),
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
    }
    return static_cast<int>(v);
  }

  /// Fails at `key` of this section (for checks between values).
  [[noreturn]] void fail_at(const char* key, const std::string& what) const {
    fail(source_, get(key).Mark(), qualified(key), what);
  }

 private:
  std::string qualified(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node get(const char* key) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined()) fail(source_, node_.Mark(), qualified(key), "missing (required)");
    return n;
  }

  std::string source_;
  YAML::Node node_;
  std::string path_;
};

void read_speed_cost(const Section& parent, SpeedCostConfig& s) {
  const Section c = parent.child("speed_cost", {"q", "range", "width"});
  s.q = c.real("q", Rule::kNonNegative);
  s.range = c.real("range", Rule::kNonNegative);
  s.width = c.real("width", Rule::kPositive);
}

void read_vehicle_agent(const Section& c, VehicleAgentConfig& v) {
  v.length = c.real("length", Rule::kPositive);
  v.width = c.real("width", Rule::kPositive);
  v.margin = c.real("margin", Rule::kAny);
}

Config read(const YAML::Node& root, const std::string& source) {
  if (!root.IsMap()) {
    fail(source, root.Mark(), "<top level>", "expected a map of sections, got " + kind_of(root));
  }
  Config c;
  c.source = source;
  const Section top(source, root, "");
  top.only({"horizon", "vehicle", "limits", "reference_line", "footprint", "cost", "primitives"});

  {
    const Section s = top.child("horizon", {"steps", "dt"});
    c.horizon.steps = s.integer("steps", 1, 1000000);
    c.horizon.dt = s.real("dt", Rule::kPositive);
  }
  {
    const Section s = top.child("vehicle", {"length", "width", "wheelbase", "l_f", "l_r",
                                            "front_overhang", "rear_overhang", "mass",
                                            "yaw_inertia", "cornering_stiffness_front",
                                            "cornering_stiffness_rear"});
    VehicleConfig& v = c.vehicle;
    v.length = s.real("length", Rule::kPositive);
    v.width = s.real("width", Rule::kPositive);
    v.wheelbase = s.real("wheelbase", Rule::kPositive);
    v.l_f = s.real("l_f", Rule::kPositive);
    v.l_r = s.real("l_r", Rule::kPositive);
    v.front_overhang = s.real("front_overhang", Rule::kNonNegative);
    v.rear_overhang = s.real("rear_overhang", Rule::kNonNegative);
    v.mass = s.real("mass", Rule::kPositive);
    v.yaw_inertia = s.real("yaw_inertia", Rule::kPositive);
    v.cornering_stiffness_front = s.real("cornering_stiffness_front", Rule::kPositive);
    v.cornering_stiffness_rear = s.real("cornering_stiffness_rear", Rule::kPositive);
    if (std::abs(v.l_f + v.l_r - v.wheelbase) > 1e-9) {
      s.fail_at("wheelbase", "must equal l_f + l_r");
    }
    if (std::abs(v.cg_to_front() + v.cg_to_rear() - v.length) > 1e-9) {
      s.fail_at("length", "must equal l_f + l_r + front_overhang + rear_overhang");
    }
  }
  {
    const Section s = top.child("limits", {"delta_min", "delta_max", "ddelta_max", "a_min",
                                           "a_max", "jerk_max", "y_min", "y_max",
                                           "road_margin"});
    LimitsConfig& l = c.limits;
    l.delta_min = s.real("delta_min");
    l.delta_max = s.real("delta_max");
    l.ddelta_max = s.real("ddelta_max", Rule::kPositive);
    l.a_min = s.real("a_min");
    l.a_max = s.real("a_max");
    l.jerk_max = s.real("jerk_max", Rule::kPositive);
    l.y_min = s.real("y_min");
    l.y_max = s.real("y_max");
    l.road_margin = s.real("road_margin", Rule::kNonNegative);
    if (!(l.delta_min < l.delta_max)) s.fail_at("delta_max", "must be greater than delta_min");
    if (!(l.a_min < l.a_max)) s.fail_at("a_max", "must be greater than a_min");
    if (!(l.y_min < l.y_max)) s.fail_at("y_max", "must be greater than y_min");
  }
  {
    const Section s = top.child("reference_line", {"curvature_smoothing"});
    c.reference_line.curvature_smoothing = s.real("curvature_smoothing", Rule::kPositive);
  }
  {
    const Section s = top.child("footprint", {"ego_circles", "vehicle_circles"});
    c.footprint.ego_circles = s.integer("ego_circles", 1, 4);
    c.footprint.vehicle_circles = s.integer("vehicle_circles", 1, 4);
  }
  {
    const Section s = top.child("cost", {"terminal_scale"});
    c.cost.terminal_scale = s.real("terminal_scale", Rule::kNonNegative);
  }

  {
    const Section p = top.child("primitives", kPrimitiveSections, "primitive");

    const Section kbm = p.child("kbm", {"lag_time"});
    c.kbm.lag_time = kbm.real("lag_time", Rule::kPositive);

    const Section dbm = p.child("dbm", {"speed_floor", "speed_floor_width"});
    c.dbm.speed_floor = dbm.real("speed_floor", Rule::kPositive);
    c.dbm.speed_floor_width = dbm.real("speed_floor_width", Rule::kPositive);

    const Section lk = p.child("lk", {"q_y", "q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot"});
    c.lk.q_y = lk.real("q_y", Rule::kNonNegative);
    c.lk.q_y_dot = lk.real("q_y_dot", Rule::kNonNegative);
    c.lk.q_theta = lk.real("q_theta", Rule::kNonNegative);
    c.lk.q_theta_dot = lk.real("q_theta_dot", Rule::kNonNegative);
    c.lk.q_delta = lk.real("q_delta", Rule::kNonNegative);
    c.lk.q_delta_dot = lk.real("q_delta_dot", Rule::kNonNegative);

    const Section av = p.child("avoid", {"q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot",
                                         "obstacle_size", "margin"});
    c.avoid.q_y_dot = av.real("q_y_dot", Rule::kNonNegative);
    c.avoid.q_theta = av.real("q_theta", Rule::kNonNegative);
    c.avoid.q_theta_dot = av.real("q_theta_dot", Rule::kNonNegative);
    c.avoid.q_delta = av.real("q_delta", Rule::kNonNegative);
    c.avoid.q_delta_dot = av.real("q_delta_dot", Rule::kNonNegative);
    c.avoid.obstacle_size = av.real("obstacle_size", Rule::kPositive);
    c.avoid.margin = av.real("margin");

    const Section lc =
        p.child("lc", {"q_y", "q_y_dot", "q_theta", "q_theta_dot", "q_delta", "q_delta_dot", "d_safe",
                       "gate_offset", "gate_width"});
    c.lc.q_y = lc.real("q_y", Rule::kNonNegative);
    c.lc.q_y_dot = lc.real("q_y_dot", Rule::kNonNegative);
    c.lc.q_theta = lc.real("q_theta", Rule::kNonNegative);
    c.lc.q_theta_dot = lc.real("q_theta_dot", Rule::kNonNegative);
    c.lc.q_delta = lc.real("q_delta", Rule::kNonNegative);
    c.lc.q_delta_dot = lc.real("q_delta_dot", Rule::kNonNegative);
    c.lc.d_safe = lc.real("d_safe", Rule::kPositive);
    c.lc.gate_offset = lc.real("gate_offset", Rule::kPositive);
    c.lc.gate_width = lc.real("gate_width", Rule::kPositive);

    const Section cs = p.child("cs", {"q_v", "q_a", "q_jerk"});
    c.cs.q_v = cs.real("q_v", Rule::kNonNegative);
    c.cs.q_a = cs.real("q_a", Rule::kNonNegative);
    c.cs.q_jerk = cs.real("q_jerk", Rule::kNonNegative);

    const Section acc = p.child("acc", {"q_gap", "q_a", "q_jerk", "d_acc", "d_safe", "lead_length"});
    c.acc.q_gap = acc.real("q_gap", Rule::kNonNegative);
    c.acc.q_a = acc.real("q_a", Rule::kNonNegative);
    c.acc.q_jerk = acc.real("q_jerk", Rule::kNonNegative);
    c.acc.d_acc = acc.real("d_acc", Rule::kNonNegative);
    c.acc.d_safe = acc.real("d_safe", Rule::kNonNegative);
    c.acc.lead_length = acc.real("lead_length", Rule::kPositive);

    const Section stop =
        p.child("stop", {"q_x", "q_v", "q_a", "q_jerk", "target_gap", "d_safe"});
    c.stop.q_x = stop.real("q_x", Rule::kNonNegative);
    c.stop.q_v = stop.real("q_v", Rule::kNonNegative);
    c.stop.q_a = stop.real("q_a", Rule::kNonNegative);
    c.stop.q_jerk = stop.real("q_jerk", Rule::kNonNegative);
    c.stop.target_gap = stop.real("target_gap", Rule::kNonNegative);
    c.stop.d_safe = stop.real("d_safe", Rule::kNonNegative);

    const Section ped = p.child("ped", {"radius", "margin", "speed_cost"});
    c.ped.radius = ped.real("radius", Rule::kPositive);
    c.ped.margin = ped.real("margin");
    read_speed_cost(ped, c.ped.speed);

    const Section pv = p.child("pv", {"length", "width", "margin"});
    read_vehicle_agent(pv, c.pv);

    const Section cv = p.child("cv", {"length", "width", "margin", "speed_cost"});
    read_vehicle_agent(cv, c.cv);
    read_speed_cost(cv, c.cv.speed);
  }
  return c;
}

}  // namespace

bool Config::operator==(const Config& o) const {
  return horizon.steps == o.horizon.steps && horizon.dt == o.horizon.dt && vehicle == o.vehicle &&
         limits == o.limits && reference_line == o.reference_line && footprint == o.footprint &&
         cost == o.cost && kbm == o.kbm && dbm == o.dbm && lk == o.lk && avoid == o.avoid &&
         lc == o.lc && cs == o.cs && acc == o.acc && stop == o.stop && ped == o.ped &&
         pv == o.pv && cv == o.cv;
}

std::span<const std::string_view> known_primitive_sections() { return kPrimitiveSections; }

Config parse_config(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail(source, e.mark, "<syntax>", e.msg);
  }
  return read(root, source);
}

Config load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument("[mpcb::primitives::load_config] cannot open configuration file '" +
                                path + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path);
}

}  // namespace mpcb::primitives

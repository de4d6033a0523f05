#include "sim/scenario/scenario_parser.hpp"

#include "config_io/strict_yaml.hpp"
#include "config_io/text_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <limits>
#include <set>
#include <sstream>

namespace mpcb::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A drive is simulated in steps of plant_step, and nothing else ends a drive whose task cannot
// end: its time limit bounds it (the benchmark's are 30 to 60 s).
constexpr double kMaxDriveTime = 600.0;  // [s]
constexpr double kMaxOccupancyHorizon = 120.0;  // [s]
constexpr double kMaxOccupancySamples = 2000.0;
constexpr double kMaxRoadLength = 20000.0;  // [m] roads are sampled along their length

std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// One mapping of the file. Every accessor declares its key as known; `finish` rejects the rest.
class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path, YAML::Mark mark,
          std::shared_ptr<std::map<std::string, std::string>> definition)
      : node_(std::move(node)),
        file_(std::move(file)),
        path_(std::move(path)),
        mark_(mark),
        definition_(std::move(definition)) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      fail_at(node_.Mark(), path_.empty() ? "<top>" : path_, "expected a mapping of keys");
    }
  }

  [[noreturn]] void fail_at(const YAML::Mark& m, const std::string& key, const std::string& msg) const {
    throw ScenarioError(where(file_, m) + ": " + key + ": " + msg);
  }
  [[noreturn]] void fail(const char* key, const std::string& msg) const {
    const YAML::Node n = present(key) ? node_[key] : YAML::Node();
    fail_at(n.IsDefined() ? n.Mark() : mark_, full(key), msg);
  }
  std::string full(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  bool present(const char* key) const { return node_.IsMap() && node_[key].IsDefined(); }

  Section section(const char* key) {
    known_.insert(key);
    if (!present(key)) return Section(YAML::Node(), file_, full(key), mark_, definition_);
    return Section(node_[key], file_, full(key), node_[key].Mark(), definition_);
  }

  void number(const char* key, double& out, double lo, double hi, bool open_lo = false) {
    known_.insert(key);
    if (present(key)) {
      const double v = scalar_number(node_[key], full(key));
      check_number(key, v, lo, hi, open_lo);
      out = v;
    }
    note(key, config_io::to_text(out));
  }
  void positive(const char* key, double& out) { number(key, out, 0.0, kInf, true); }
  void non_negative(const char* key, double& out) { number(key, out, 0.0, kInf); }
  void probability(const char* key, double& out) { number(key, out, 0.0, 1.0); }

  void integer(const char* key, int& out, int lo, int hi) {
    known_.insert(key);
    if (present(key)) {
      const int v = scalar_integer(node_[key], full(key));
      if (v < lo || v > hi) {
        fail(key, "value " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
      }
      out = v;
    }
    note(key, std::to_string(out));
  }

  void range(const char* key, Range& out, double lo, double hi) {
    known_.insert(key);
    if (present(key)) {
      const YAML::Node n = node_[key];
      if (!n.IsSequence() || n.size() != 2) fail(key, "expected a range [min, max]");
      Range r{scalar_number(n[0], full(key) + "[0]"), scalar_number(n[1], full(key) + "[1]")};
      if (r.min > r.max) fail(key, "min " + show(r.min) + " is greater than max " + show(r.max));
      check_number(key, r.min, lo, hi, false);
      check_number(key, r.max, lo, hi, false);
      out = r;
    }
    note(key, "[" + config_io::to_text(out.min) + ", " + config_io::to_text(out.max) + "]");
  }

  void int_range(const char* key, IntRange& out, int lo, int hi) {
    known_.insert(key);
    if (present(key)) {
      const YAML::Node n = node_[key];
      if (!n.IsSequence() || n.size() != 2) fail(key, "expected a range [min, max] of integers");
      IntRange r{scalar_integer(n[0], full(key) + "[0]"), scalar_integer(n[1], full(key) + "[1]")};
      if (r.min > r.max) {
        fail(key, "min " + std::to_string(r.min) + " is greater than max " + std::to_string(r.max));
      }
      if (r.min < lo || r.max > hi) {
        fail(key, "range [" + std::to_string(r.min) + ", " + std::to_string(r.max) +
                      "] is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      }
      out = r;
    }
    note(key, "[" + std::to_string(out.min) + ", " + std::to_string(out.max) + "]");
  }

  /// A sequence of mappings under `key`, each read by `read(element)` (absent: nothing).
  template <class Read>
  void sequence(const char* key, Read read) {
    known_.insert(key);
    note(key, std::to_string(present(key) ? node_[key].size() : 0));
    if (!present(key)) return;
    const YAML::Node n = node_[key];
    if (!n.IsSequence()) fail(key, "expected a list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      Section element(n[i], file_, full(key) + "[" + std::to_string(i) + "]", n[i].Mark(), definition_);
      read(element);
      element.finish();
    }
  }

  void boolean(const char* key, bool& out) {
    known_.insert(key);
    if (present(key)) {
      const YAML::Node n = node_[key];
      const std::string v = n.IsScalar() ? n.Scalar() : std::string();
      if (v != "true" && v != "false") fail(key, "expected true or false");
      out = v == "true";
    }
    note(key, out ? "true" : "false");
  }

  void text(const char* key, std::string& out) {
    known_.insert(key);
    if (present(key)) {
      const YAML::Node n = node_[key];
      if (!n.IsScalar()) fail(key, "expected a string");
      out = n.Scalar();
    }
    note(key, out);
  }

  void finish() const {
    if (!node_.IsMap()) return;
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node_) {
      // A map or list as a key ("? [a]: 1"; found by fuzzing): as<std::string> would throw a
      // YAML exception that is no ScenarioError.
      if (!kv.first.IsScalar()) fail_at(kv.first.Mark(), path_.empty() ? "<top>" : path_, "a key must be a name");
      const std::string k = kv.first.Scalar();
      // yaml-cpp keeps both entries of a repeated key and reads the first: the second would be
      // ignored without a word.
      if (const auto [it, fresh] = seen.emplace(k, kv.first.Mark()); !fresh) {
        fail_at(kv.first.Mark(), path_.empty() ? k : path_ + "." + k,
                "duplicate key (first at line " + std::to_string(it->second.line + 1) + ")");
      }
      if (!known_.count(k)) {
        std::string list;
        for (const auto& x : known_) list += (list.empty() ? "" : ", ") + x;
        fail_at(kv.first.Mark(), path_.empty() ? k : path_ + "." + k,
                "unknown key (known here: " + list + ")");
      }
    }
  }

 private:
  double scalar_number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail_at(n.Mark(), key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail_at(n.Mark(), key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail_at(n.Mark(), key, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }
  int scalar_integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail_at(n.Mark(), key, "expected an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail_at(n.Mark(), key, "expected an integer, got '" + n.Scalar() + "'");
    }
  }
  void check_number(const char* key, double v, double lo, double hi, bool open_lo) const {
    const bool low = open_lo ? !(v > lo) : !(v >= lo);
    if (low || v > hi) {
      fail(key, "value " + show(v) + " is out of range " + (open_lo ? "(" : "[") + show(lo) + ", " +
                    show(hi) + "]");
    }
  }

  /// Records the value a key ended with (read or default) in the scenario's definition.
  void note(const char* key, const std::string& value) { (*definition_)[full(key)] = value; }

  YAML::Node node_;
  std::string file_, path_;
  YAML::Mark mark_;
  std::set<std::string> known_;
  std::shared_ptr<std::map<std::string, std::string>> definition_;
};

void read_common(Section& top, Scenario& sc) {
  top.text("name", sc.name);
  if (const std::string problem = scenario_name_problem(sc.name); !problem.empty()) {
    top.fail("name", "'" + sc.name + "' " + problem);
  }
  {
    Section s = top.section("simulation");
    SimulationSettings& x = sc.simulation;
    s.number("control_period", x.control_period, 1e-4, 1.0);
    s.number("plant_step", x.plant_step, 1e-5, 1.0);
    s.number("observation_radius", x.observation_radius, 0.0, 1000.0, true);
    s.integer("prediction_log_every", x.prediction_log_every, 0, 1000000);
    s.number("occupancy_horizon", x.occupancy_horizon, 0.0, kMaxOccupancyHorizon, true);
    s.number("occupancy_step", x.occupancy_step, 1e-3, 10.0);
    // Sampled every cycle for every agent and zone: a bound keeps a cycle's work bounded.
    if (x.occupancy_horizon / x.occupancy_step > kMaxOccupancySamples) {
      s.fail("occupancy_step", "occupancy_horizon / occupancy_step is " + show(x.occupancy_horizon / x.occupancy_step) +
                                   " samples per prediction; at most " + show(kMaxOccupancySamples));
    }
    s.number("occupancy_margin", x.occupancy_margin, 0.0, 10.0);
    s.boolean("observe_friction", x.observe_friction);
    const double ratio = x.control_period / x.plant_step;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      s.fail("plant_step", "must divide control_period (" + show(x.control_period) + ")");
    }
    s.finish();
  }
  {
    Section s = top.section("ego_vehicle");
    VehicleParams& p = sc.ego_vehicle;
    // Bounds of road vehicles (a city car to a loaded truck), not just > 0: a mass of 1e-300
    // would pass > 0 and make the dynamics meaningless.
    s.number("length", p.length, 0.5, 30.0);
    s.number("width", p.width, 0.3, 5.0);
    s.number("lf", p.lf, 0.1, 10.0);
    s.number("lr", p.lr, 0.1, 10.0);
    s.number("mass", p.mass, 50.0, 100000.0);
    s.number("yaw_inertia", p.yaw_inertia, 10.0, 1e7);
    s.number("cornering_stiffness_front", p.cf, 1e3, 1e7);
    s.number("cornering_stiffness_rear", p.cr, 1e3, 1e7);
    s.number("friction", p.mu, 0.05, 2.0);
    s.number("steering_max", p.delta_max, 0.0, 1.5, true);
    s.positive("steering_rate_max", p.delta_rate_max);
    s.number("acceleration_min", p.a_min, -kInf, 0.0);
    s.number("acceleration_max", p.a_max, 0.0, kInf);
    s.positive("jerk_max", p.jerk_max);
    s.non_negative("kinematic_below", p.v_kinematic);
    s.positive("dynamic_above", p.v_dynamic);
    s.positive("relax_time", p.relax_time);
    if (!(p.v_dynamic > p.v_kinematic)) s.fail("dynamic_above", "must be greater than kinematic_below");
    s.finish();
  }
  {
    Section s = top.section("agents");
    AgentDimensions& a = sc.agents;
    s.number("vehicle_length", a.vehicle_length, 0.5, 30.0);
    s.number("vehicle_width", a.vehicle_width, 0.3, 5.0);
    s.number("pedestrian_radius", a.pedestrian_radius, 0.05, 2.0);
    s.number("obstacle_size", a.obstacle_size, 0.05, 50.0);
    s.finish();
  }
  {
    Section s = top.section("spawn");
    s.non_negative("min_vehicle_gap", sc.spawn.min_vehicle_gap);
    s.integer("max_attempts", sc.spawn.max_attempts, 1, 100000000);
    s.finish();
  }
  {
    Section s = top.section("erratic");
    ErraticSettings& e = sc.erratic;
    s.probability("braking_probability", e.braking_probability);
    s.range("braking_time", e.braking_time, 0.0, 600.0);
    s.range("braking_deceleration", e.braking_deceleration, 0.1, 15.0);
    s.range("braking_to_speed", e.braking_to_speed, 0.0, 100.0);
    s.range("braking_hold", e.braking_hold, 0.0, 600.0);
    s.number("resume_acceleration", e.resume_acceleration, 0.1, 10.0);
    s.probability("turn_back_probability", e.turn_back_probability);
    s.range("turn_back_after", e.turn_back_after, 0.0, 1000.0);
    s.range("turn_back_pause", e.turn_back_pause, 0.0, 600.0);
    s.finish();
  }
  sc.zones.clear();
  top.sequence("zones", [&](Section& s) {
    builder::RoadZone z;
    z.id = static_cast<int>(sc.zones.size());
    s.text("kind", z.kind);
    if (z.kind.empty()) s.fail("kind", "a zone needs a kind");
    s.integer("id", z.id, 0, 1000000000);
    s.number("s_begin", z.s_begin, -kInf, kInf);
    s.number("s_end", z.s_end, -kInf, kInf);
    s.number("d_right", z.d_right, -kInf, kInf);
    s.number("d_left", z.d_left, -kInf, kInf);
    s.number("value", z.value, -kInf, kInf);
    if (!s.present("s_begin") || !s.present("s_end")) s.fail("s_end", "a zone needs s_begin and s_end");
    if (z.s_end < z.s_begin) s.fail("s_end", "must not be less than s_begin");
    if (z.d_left < z.d_right) s.fail("d_left", "must not be less than d_right");
    for (const builder::RoadZone& other : sc.zones) {
      if (other.id == z.id) s.fail("id", "zone id " + std::to_string(z.id) + " is used twice");
    }
    sc.zones.push_back(z);
  });
}

/// The `road` and `ego` sections of the straight multi-lane scenarios (AL, OA).
template <class Settings>
void read_lanes_and_ego(Section& top, Settings& x) {
  {
    Section s = top.section("road");
    s.integer("lanes", x.lanes, 1, 20);
    s.number("lane_width", x.lane_width, 0.0, 10.0, true);
    s.number("length", x.road_length, 0.0, kMaxRoadLength, true);
    s.finish();
  }
  {
    Section s = top.section("ego");
    s.integer("lane", x.ego_lane, 0, 19);
    s.non_negative("s", x.ego_s);
    s.non_negative("speed", x.ego_speed);
    if (x.ego_lane >= x.lanes) s.fail("lane", "the road has only " + std::to_string(x.lanes) + " lanes");
    if (x.ego_s >= x.road_length) s.fail("s", "must be less than road.length");
    s.finish();
  }
}

void read_al(Section& top, AlSettings& x) {
  read_lanes_and_ego(top, x);
  {
    Section s = top.section("lead");
    s.range("gap", x.lead_gap, 0.0, kInf);
    s.range("speed", x.lead_speed, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("target_lane_traffic");
    s.integer("lane", x.target_lane, 0, 19);
    s.int_range("count", x.target_count, 0, 1000);
    s.range("rear_offset", x.target_rear_offset, -kInf, kInf);
    s.range("speed", x.target_speed, 0.0, kInf);
    if (x.target_lane >= x.lanes) s.fail("lane", "the road has only " + std::to_string(x.lanes) + " lanes");
    if (x.target_lane == x.ego_lane) s.fail("lane", "must differ from ego.lane");
    s.finish();
  }
  {
    Section s = top.section("traffic_behind");
    s.int_range("count", x.behind_count, 0, 1000);
    s.range("gap", x.behind_gap, 0.0, kInf);
    s.range("speed", x.behind_speed, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("task");
    s.non_negative("switch_time", x.switch_time);
    s.positive("acc_gap", x.acc_gap);
    s.non_negative("acc_speed", x.acc_speed);
    s.non_negative("lane_change_speed", x.lane_change_speed);
    s.finish();
  }
  {
    Section s = top.section("end");
    s.number("time", x.end_time, 0.0, kMaxDriveTime, true);
    s.positive("lateral_tolerance", x.lateral_tolerance);
    s.positive("heading_tolerance", x.heading_tolerance);
    s.finish();
  }
}

void read_oa(Section& top, OaSettings& x) {
  read_lanes_and_ego(top, x);
  {
    Section s = top.section("obstacles");
    s.int_range("count", x.obstacle_count, 1, 1000);
    s.range("first_distance", x.first_obstacle, 0.0, kInf);
    s.range("spacing", x.obstacle_spacing, 0.0, kInf);
    s.range("lateral_offset", x.obstacle_lateral, -kInf, kInf);
    s.probability("extra_probability", x.extra_probability);
    s.range("extra_distance", x.extra_distance, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("parallel_traffic");
    s.int_range("count", x.parallel_count, 0, 1000);
    s.range("offset", x.parallel_offset, -kInf, kInf);
    s.range("speed", x.parallel_speed, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("task");
    s.non_negative("speed", x.cruise_speed);
    s.positive("avoid_trigger", x.avoid_trigger);
    s.non_negative("avoid_release", x.avoid_release);
    s.finish();
  }
  {
    Section s = top.section("end");
    s.non_negative("beyond_last_obstacle", x.end_beyond_last);
    s.number("time_limit", x.time_limit, 0.0, kMaxDriveTime, true);
    // Success asks the front bumper to pass the farthest obstacle; where that can lie beyond the
    // road's end, a drive could only succeed off the road.
    double farthest = x.ego_s + x.first_obstacle.max + (x.obstacle_count.max - 1) * x.obstacle_spacing.max;
    if (x.extra_probability > 0.0) farthest = std::max(farthest, x.ego_s + x.extra_distance.max);
    if (farthest + x.end_beyond_last >= x.road_length) {
      std::ostringstream m;
      m << "the farthest obstacle the ranges allow (X = " << farthest << " m) plus this must lie before road.length ("
        << x.road_length << " m)";
      s.fail("beyond_last_obstacle", m.str());
    }
    s.finish();
  }
}

void read_ti(Section& top, TiSettings& x) {
  {
    Section s = top.section("road");
    s.number("lane_width", x.lane_width, 0.0, 10.0, true);
    s.number("junction_size", x.junction_size, 0.0, 200.0, true);
    s.number("arm_length", x.arm_length, 0.0, kMaxRoadLength, true);
    s.positive("turn_radius", x.turn_radius);
    if (x.junction_size < 2.0 * x.lane_width - 1e-9) {
      s.fail("junction_size", "must hold both lanes (>= 2 lane_width)");
    }
    const double r_max = 0.5 * x.junction_size + 0.5 * x.lane_width;
    if (x.turn_radius > r_max + 1e-9 || x.turn_radius <= 0.5 * x.lane_width) {
      s.fail("turn_radius", "must lie in (lane_width/2, junction_size/2 + lane_width/2] = (" +
                                show(0.5 * x.lane_width) + ", " + show(r_max) + "]");
    }
    s.finish();
  }
  {
    Section s = top.section("ego");
    s.non_negative("front_gap_to_junction", x.ego_front_gap);
    s.non_negative("speed", x.ego_speed);
    s.finish();
  }
  {
    Section s = top.section("speed_reference");
    s.non_negative("near", x.speed_near);
    s.non_negative("far", x.speed_far);
    s.non_negative("near_distance", x.near_distance);
    s.finish();
  }
  {
    Section s = top.section("crossing_traffic");
    s.int_range("count", x.crossing_count, 0, 1000);
    s.range("speed", x.crossing_speed, 0.0, kInf);
    s.range("arrival_time", x.crossing_arrival, 0.0, kInf);
    s.non_negative("min_separation", x.crossing_separation);
    s.finish();
  }
  {
    Section s = top.section("pedestrians");
    s.int_range("count", x.pedestrian_count, 0, 1000);
    s.non_negative("crosswalk_distance", x.crosswalk_distance);
    s.positive("crosswalk_width", x.crosswalk_width);
    s.range("speed", x.pedestrian_speed, 0.0, kInf);
    s.range("start_time", x.pedestrian_start, 0.0, kInf);
    s.probability("stop_probability", x.stop_probability);
    s.range("stop_duration", x.stop_duration, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("end");
    s.non_negative("exit_distance", x.exit_distance);
    s.number("time_limit", x.time_limit, 0.0, kMaxDriveTime, true);
    if (x.exit_distance > x.arm_length) s.fail("exit_distance", "must not exceed road.arm_length");
    s.finish();
  }
}

void read_sd(Section& top, SdSettings& x) {
  {
    Section s = top.section("road");
    s.number("width", x.road_width, 0.0, 100.0, true);
    s.number("length", x.road_length, 0.0, kMaxRoadLength, true);
    s.non_negative("stop_line", x.stop_line);
    if (x.stop_line >= x.road_length) s.fail("stop_line", "must be less than road.length");
    s.finish();
  }
  {
    Section s = top.section("ego");
    s.non_negative("s", x.ego_s);
    s.non_negative("speed", x.ego_speed);
    if (x.ego_s >= x.stop_line) s.fail("s", "must be before road.stop_line");
    s.finish();
  }
  {
    Section s = top.section("pedestrians");
    s.int_range("count", x.pedestrian_count, 0, 1000);
    s.probability("crossing_probability", x.crossing_probability);
    s.range("speed", x.pedestrian_speed, 0.0, kInf);
    s.range("start_time", x.pedestrian_start, 0.0, kInf);
    s.range("position", x.pedestrian_position, 0.0, kInf);
    s.range("edge_distance", x.edge_distance, 0.0, kInf);
    s.finish();
  }
  {
    Section s = top.section("task");
    s.non_negative("speed", x.cruise_speed);
    s.positive("stop_trigger", x.stop_trigger);
    s.finish();
  }
  {
    Section s = top.section("end");
    s.positive("stop_window", x.stop_window);
    s.positive("standstill_speed", x.standstill_speed);
    s.non_negative("standstill_time", x.standstill_time);
    s.number("time_limit", x.time_limit, 0.0, kMaxDriveTime, true);
    s.finish();
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(where(file_name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  const auto definition = std::make_shared<std::map<std::string, std::string>>();
  Section top(root, file_name, "", YAML::Mark(), definition);
  if (!top.present("scenario")) {
    throw ScenarioError(file_name + ": scenario: missing (one of AL, OA, TI, SD)");
  }
  std::string kind_text;
  top.text("scenario", kind_text);
  ScenarioKind kind;
  if (kind_text == "AL") kind = ScenarioKind::kAL;
  else if (kind_text == "OA") kind = ScenarioKind::kOA;
  else if (kind_text == "TI") kind = ScenarioKind::kTI;
  else if (kind_text == "SD") kind = ScenarioKind::kSD;
  else top.fail("scenario", "unknown scenario '" + kind_text + "' (one of AL, OA, TI, SD)");

  Scenario sc = default_scenario(kind);
  read_common(top, sc);
  std::visit(
      [&](auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, AlSettings>) read_al(top, x);
        if constexpr (std::is_same_v<T, OaSettings>) read_oa(top, x);
        if constexpr (std::is_same_v<T, TiSettings>) read_ti(top, x);
        if constexpr (std::is_same_v<T, SdSettings>) read_sd(top, x);
      },
      sc.settings);
  top.finish();
  // Key order is the map's (bytes), so the text does not depend on how the file is laid out.
  std::string text_of_definition;
  for (const auto& [key, value] : *definition) text_of_definition += key + "=" + value + "\n";
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(config_io::fnv1a64(text_of_definition)));
  sc.definition_hash = hash;
  return sc;
}

Scenario builtin_scenario(ScenarioKind kind) {
  return parse_scenario(std::string("scenario: ") + to_string(kind) + "\n", std::string("built-in ") + to_string(kind));
}

Scenario load_scenario(const std::string& path) {
  std::string text;
  try {
    text = config_io::read_text_file(path);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string(e.what()) + " (the scenario file)");
  }
  return parse_scenario(text, path);
}

}  // namespace mpcb::sim

#include "report/results.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace mpcb::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    default: return "something else";
  }
}

/// Validates one JSON document and names the offending field in its errors.
class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ResultsError(file_ + ": " + (path.empty() ? std::string("document") : path) + ": " + what);
  }

  const json& field(const json& obj, const std::string& path, const char* key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing field");
    return *it;
  }
  const json& object(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    if (!j.is_object()) fail(join(path, key), std::string("expected an object, got ") + type_name(j));
    return j;
  }
  const json& array(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    expect_array(j, join(path, key));
    return j;
  }
  /// An array that may be absent (treated as empty).
  const json& optional_array(const json& obj, const std::string& path, const char* key) const {
    static const json empty = json::array();
    const auto it = obj.find(key);
    if (it == obj.end()) return empty;
    expect_array(*it, join(path, key));
    return *it;
  }
  double number(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    if (!j.is_number()) fail(join(path, key), std::string("expected a number, got ") + type_name(j));
    return j.get<double>();
  }
  /// A number, or null (a NaN written by a JSON library).
  void number_or_null(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    if (!j.is_number() && !j.is_null())
      fail(join(path, key), std::string("expected a number, got ") + type_name(j));
  }
  long long integer(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    if (!j.is_number_integer() && !j.is_number_unsigned())
      fail(join(path, key), std::string("expected an integer, got ") + type_name(j));
    return j.get<long long>();
  }
  std::string string(const json& obj, const std::string& path, const char* key) const {
    const json& j = field(obj, path, key);
    if (!j.is_string()) fail(join(path, key), std::string("expected a string, got ") + type_name(j));
    return j.get<std::string>();
  }
  void expect_array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, std::string("expected an array, got ") + type_name(j));
  }
  void point(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
      fail(path, "expected a point [x, y] of two numbers");
  }
  /// An array of points with at least `min_size` of them.
  void points(const json& j, const std::string& path, std::size_t min_size) const {
    expect_array(j, path);
    if (j.size() < min_size) fail(path, "expected at least " + std::to_string(min_size) + " points");
    for (std::size_t i = 0; i < j.size(); ++i) point(j[i], index(path, i));
  }
  void points(const json& obj, const std::string& path, const char* key, std::size_t min_size) const {
    points(field(obj, path, key), join(path, key), min_size);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  std::string file_;
};

json read_json(const fs::path& file, const std::string& display_name) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ResultsError(display_name + ": cannot open the file");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number too large (found by fuzzing)
    throw ResultsError(display_name + ": not valid JSON (" + e.what() + ")");
  }
}

void check_stats(const Checker& c, const json& sc, const std::string& path, const char* key) {
  const json& s = c.object(sc, path, key);
  const std::string p = Checker::join(path, key);
  for (const char* k : {"mean", "p50", "p99", "max"}) c.number(s, p, k);
}

}  // namespace

bool parse_drive_id(const std::string& text, std::string& scenario, long long& seed) {
  std::string s = fs::path(text).filename().string();
  if (s.size() > 5 && s.ends_with(".json")) s.resize(s.size() - 5);
  const auto us = s.rfind('_');
  if (us == std::string::npos || us == 0 || us + 1 >= s.size()) return false;
  const std::string digits = s.substr(us + 1);
  if (!std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    return false;
  if (digits.size() > 18) return false;
  scenario = s.substr(0, us);
  seed = std::stoll(digits);
  return true;
}

Summary load_summary(const fs::path& results_dir) {
  if (!fs::is_directory(results_dir))
    throw ResultsError(results_dir.string() + ": not a directory (expected a results DIR written by `mpcb run --out DIR`)");
  const fs::path file = results_dir / "summary.json";
  const std::string name = file.string();
  if (!fs::exists(file)) throw ResultsError(name + ": missing (is " + results_dir.string() + " a results DIR?)");
  Summary out;
  out.json = read_json(file, name);
  const Checker c(name);
  if (!out.json.is_object()) c.fail("", std::string("expected an object, got ") + type_name(out.json));
  if (out.json.contains("configuration_hash")) {  // absent in summaries older than the record
    out.configuration_hash = c.string(out.json, "", "configuration_hash");
    c.object(out.json, "", "configuration");
  }
  for (const auto& [key, field] :
       {std::pair{"base_seed", &out.base_seed}, std::pair{"drives_per_scenario", &out.drives_per_scenario}}) {
    if (!out.json.contains(key)) continue;
    *field = c.integer(out.json, "", key);
    if (*field < 0) c.fail(key, "must not be negative");
  }
  const json& scenarios = c.object(out.json, "", "scenarios");
  if (scenarios.empty()) c.fail("scenarios", "no scenario in the run");
  for (const auto& [key, sc] : scenarios.items()) {
    const std::string p = "scenarios." + key;
    if (!sc.is_object()) c.fail(p, std::string("expected an object, got ") + type_name(sc));
    ScenarioSummary s;
    s.name = key;
    s.drives = c.integer(sc, p, "drives");
    s.successes = c.integer(sc, p, "successes");
    s.success_rate = c.number(sc, p, "success_rate");
    if (s.drives < 0 || s.successes < 0 || s.successes > s.drives)
      c.fail(p + ".successes", "must lie between 0 and drives (" + std::to_string(s.drives) + ")");
    if (s.success_rate < 0.0 || s.success_rate > 1.0) c.fail(p + ".success_rate", "must lie in [0, 1]");
    const json& failures = c.array(sc, p, "failures");
    for (std::size_t i = 0; i < failures.size(); ++i) {
      const std::string fp = Checker::index(p + ".failures", i);
      if (!failures[i].is_object()) c.fail(fp, std::string("expected an object, got ") + type_name(failures[i]));
      s.failures.push_back({c.integer(failures[i], fp, "seed"), c.string(failures[i], fp, "reason")});
    }
    for (const char* k : {"primitives_used", "mpc_sets", "saved_drives"}) {
      const json& a = c.array(sc, p, k);
      for (std::size_t i = 0; i < a.size(); ++i)
        if (!a[i].is_string())
          c.fail(Checker::index(Checker::join(p, k), i), std::string("expected a string, got ") + type_name(a[i]));
    }
    for (const char* k : {"build_ms", "solve_ms", "cycle_ms"}) check_stats(c, sc, p, k);
    const json& by_nx = c.array(sc, p, "by_state_dim");
    for (std::size_t i = 0; i < by_nx.size(); ++i) {
      const std::string bp = Checker::index(p + ".by_state_dim", i);
      if (!by_nx[i].is_object()) c.fail(bp, std::string("expected an object, got ") + type_name(by_nx[i]));
      c.integer(by_nx[i], bp, "nx");
      c.integer(by_nx[i], bp, "cycles");
      for (const char* k : {"build_mean_ms", "build_max_ms", "solve_mean_ms", "solve_max_ms"})
        c.number(by_nx[i], bp, k);
    }
    for (const auto& d : sc["saved_drives"]) s.saved_drives.push_back(d.get<std::string>());
    if (sc.contains("fallback") && c.object(sc, p, "fallback").contains("per_drive")) {
      const std::string fp = p + ".fallback";
      const json& per_drive = c.array(sc.at("fallback"), fp, "per_drive");
      for (std::size_t i = 0; i < per_drive.size(); ++i) {
        const std::string dp = Checker::index(fp + ".per_drive", i);
        if (!per_drive[i].is_object()) c.fail(dp, std::string("expected an object, got ") + type_name(per_drive[i]));
        s.fallback_cycles[c.integer(per_drive[i], dp, "seed")] += c.integer(per_drive[i], dp, "cycles");
      }
      s.fallback_recorded = true;
    }
    out.scenarios.push_back(std::move(s));
  }
  return out;
}

namespace {
void flatten(const json& j, const std::string& path, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, path.empty() ? k : path + "." + k, out);
  } else {
    out[path] = j.dump();
  }
}
}  // namespace

std::vector<std::string> configuration_differences(const json& a, const json& b) {
  std::map<std::string, std::string> fa, fb;
  if (a.is_object()) flatten(a, "", fa);
  if (b.is_object()) flatten(b, "", fb);
  std::vector<std::string> keys;
  for (const auto& [k, v] : fa) {
    const auto it = fb.find(k);
    if (it == fb.end() || it->second != v) keys.push_back(k);
  }
  for (const auto& [k, v] : fb) {
    if (!fa.count(k)) keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

json configuration_value(const json& configuration, const std::string& key) {
  const json* at = &configuration;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = key.find('.', from);
    const std::string part = key.substr(from, dot - from);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    if (dot == std::string::npos) return *at;
    from = dot + 1;
  }
}

json load_drive(const fs::path& file, const std::string& display_name) {
  json d = read_json(file, display_name);
  const Checker c(display_name);
  if (!d.is_object()) c.fail("", std::string("expected an object, got ") + type_name(d));
  c.string(d, "", "scenario");
  c.integer(d, "", "seed");
  c.string(d, "", "outcome");
  if (c.number(d, "", "frame_dt") <= 0.0) c.fail("frame_dt", "must be positive");

  const json& map = c.object(d, "", "map");
  const json& lanes = c.array(map, "map", "lanes");
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const std::string lp = Checker::index("map.lanes", i);
    if (!lanes[i].is_object()) c.fail(lp, std::string("expected an object, got ") + type_name(lanes[i]));
    c.points(lanes[i], lp, "left", 2);
    c.points(lanes[i], lp, "right", 2);
    if (lanes[i].contains("centre")) c.points(lanes[i], lp, "centre", 0);
  }
  const json& drivable = c.array(map, "map", "drivable");
  for (std::size_t i = 0; i < drivable.size(); ++i) c.points(drivable[i], Checker::index("map.drivable", i), 3);
  const json& crosswalks = c.optional_array(map, "map", "crosswalks");
  for (std::size_t i = 0; i < crosswalks.size(); ++i)
    c.points(crosswalks[i], Checker::index("map.crosswalks", i), 3);
  const json& stop_lines = c.optional_array(map, "map", "stop_lines");
  for (std::size_t i = 0; i < stop_lines.size(); ++i)
    c.points(stop_lines[i], Checker::index("map.stop_lines", i), 2);
  if (map.contains("reference_path")) c.points(map, "map", "reference_path", 0);

  const json& ego = c.object(d, "", "ego");
  c.number(ego, "ego", "length");
  c.number(ego, "ego", "width");

  std::set<std::string> ids;
  const json& agents = c.array(d, "", "agents");
  static const std::set<std::string> kinds = {"vehicle", "pedestrian", "obstacle", "parallel_vehicle",
                                              "crossing_vehicle"};
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::string ap = Checker::index("agents", i);
    if (!agents[i].is_object()) c.fail(ap, std::string("expected an object, got ") + type_name(agents[i]));
    const std::string id = std::to_string(c.integer(agents[i], ap, "id"));
    if (!ids.insert(id).second) c.fail(ap + ".id", "duplicate agent id " + id);
    const std::string kind = c.string(agents[i], ap, "kind");
    if (!kinds.contains(kind)) c.fail(ap + ".kind", "unknown kind '" + kind + "' (expected vehicle, pedestrian or obstacle)");
    c.number(agents[i], ap, "length");
    c.number(agents[i], ap, "width");
  }

  const json& frames = c.array(d, "", "frames");
  if (frames.empty()) c.fail("frames", "a drive needs at least one frame");
  double last_t = -1e300;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const json& f = frames[k];
    const std::string fp = Checker::index("frames", k);
    if (!f.is_object()) c.fail(fp, std::string("expected an object, got ") + type_name(f));
    const double t = c.number(f, fp, "t");
    if (t < last_t) c.fail(fp + ".t", "time goes backwards");
    last_t = t;
    const json& e = c.object(f, fp, "ego");
    for (const char* k2 : {"x", "y", "yaw", "v", "delta", "a"}) c.number(e, fp + ".ego", k2);
    const json& fa = c.array(f, fp, "agents");
    for (std::size_t i = 0; i < fa.size(); ++i) {
      const std::string ap = Checker::index(fp + ".agents", i);
      if (!fa[i].is_object()) c.fail(ap, std::string("expected an object, got ") + type_name(fa[i]));
      const std::string id = std::to_string(c.integer(fa[i], ap, "id"));
      if (!ids.contains(id)) c.fail(ap + ".id", "agent " + id + " is not declared in 'agents'");
      for (const char* k2 : {"x", "y", "yaw"}) c.number(fa[i], ap, k2);
    }
    const json& pred = c.object(f, fp, "predicted");
    for (const auto& [key, traj] : pred.items()) {
      if (key != "ego" && !ids.contains(key))
        c.fail(fp + ".predicted." + key, "not 'ego' nor a declared agent id");
      c.points(traj, fp + ".predicted." + key, 0);
    }
    c.string(f, fp, "primitives");
    c.integer(f, fp, "nx");
    for (const char* k2 : {"ddelta", "da", "residual", "build_ms", "solve_ms"}) c.number_or_null(f, fp, k2);
  }
  return d;
}

std::vector<DriveRef> default_drives(const Summary& summary, int max_failures) {
  std::vector<DriveRef> out;
  for (const ScenarioSummary& sc : summary.scenarios) {
    std::set<long long> failed;
    for (const Failure& f : sc.failures) failed.insert(f.seed);
    bool have_success = false;
    int n_failures = 0;
    for (const std::string& rel : sc.saved_drives) {
      DriveRef r;
      // Exactly drives/<SC>_<seed>.json: a summary must not point the report at files outside DIR.
      if (!parse_drive_id(rel, r.scenario, r.seed) || r.scenario != sc.name ||
          rel != "drives/" + sc.name + "_" + std::to_string(r.seed) + ".json")
        throw ResultsError("summary.json: scenarios." + sc.name + ".saved_drives: '" + rel +
                           "' is not named drives/" + sc.name + "_<seed>.json");
      r.id = r.scenario + "_" + std::to_string(r.seed);
      r.file = rel;
      if (failed.contains(r.seed)) {
        if (max_failures > 0 && n_failures >= max_failures) continue;
        ++n_failures;
      } else {
        if (have_success) continue;
        have_success = true;
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

std::vector<DriveRef> named_drives(const fs::path& results_dir, const std::vector<std::string>& ids) {
  std::vector<DriveRef> out;
  for (const std::string& id : ids) {
    DriveRef r;
    if (!parse_drive_id(id, r.scenario, r.seed))
      throw ResultsError("drive '" + id + "': expected <scenario>_<seed>, for example AL_0");
    r.id = r.scenario + "_" + std::to_string(r.seed);
    r.file = fs::path("drives") / (r.id + ".json");
    if (!fs::exists(results_dir / r.file))
      throw ResultsError("drive '" + id + "': " + (results_dir / r.file).string() + " not found");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace mpcb::report

#include "commonroad/importer.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace mpcb::commonroad {

namespace {

/// Converts pugixml's byte offsets to 1-based line numbers.
class LineTable {
 public:
  explicit LineTable(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto it = std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<std::size_t>(offset));
    return static_cast<int>(it - newlines_.begin()) + 1;
  }

 private:
  std::vector<std::size_t> newlines_;
};

class Reader {
 public:
  Reader(const std::string& text, std::string source) : lines_(text), source_(std::move(source)) {}

  int line(const pugi::xml_node& n) const { return lines_.line_of(n.offset_debug()); }
  std::string where(const pugi::xml_node& n) const { return source_ + ":" + std::to_string(line(n)); }

  /// "<file>:<line>: <element> <id>: <reason>" for the element `owner` (its id if it has one)
  /// about its part `at`.
  [[noreturn]] void fail(const pugi::xml_node& at, const pugi::xml_node& owner, const std::string& reason) const {
    std::string who = owner.name();
    if (owner.attribute("id")) who += std::string(" ") + owner.attribute("id").value();
    throw ImportError(where(at) + ": " + who + ": " + reason);
  }
  void warn(const pugi::xml_node& at, const std::string& what) {
    warnings_.push_back(where(at) + ": " + what);
  }
  std::vector<std::string> take_warnings() { return std::move(warnings_); }

  pugi::xml_node child(const pugi::xml_node& n, const char* name, const pugi::xml_node& owner) const {
    pugi::xml_node c = n.child(name);
    if (!c) fail(n, owner, std::string("missing <") + name + ">");
    return c;
  }

  double number(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    const std::string text = n.text().as_string();
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    std::string rest(end);
    rest.erase(std::remove_if(rest.begin(), rest.end(), [](unsigned char c) { return std::isspace(c); }), rest.end());
    if (end == begin || !rest.empty() || errno == ERANGE) {
      fail(n, owner, "<" + std::string(n.name()) + "> is not a number: '" + text + "'");
    }
    if (!std::isfinite(v)) fail(n, owner, "<" + std::string(n.name()) + "> is not finite: '" + text + "'");
    return v;
  }
  int integer(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    const double v = number(n, owner);
    if (v != std::floor(v) || std::fabs(v) > 1e9) {
      fail(n, owner, "<" + std::string(n.name()) + "> is not an integer: '" + n.text().as_string() + "'");
    }
    return static_cast<int>(v);
  }
  int id(const pugi::xml_node& n) const {
    const pugi::xml_attribute a = n.attribute("id");
    if (!a) fail(n, n, "missing attribute id");
    return positive_int(a.value(), n, n, "id");
  }
  int ref(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    const pugi::xml_attribute a = n.attribute("ref");
    if (!a) fail(n, owner, std::string("<") + n.name() + "> without attribute ref");
    return positive_int(a.value(), n, owner, std::string("<") + n.name() + "> ref");
  }
  int positive_int(const std::string& text, const pugi::xml_node& at, const pugi::xml_node& owner,
                   const std::string& what) const {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v <= 0 || v > 2147483647L) {
      fail(at, owner, what + " '" + text + "' is not a positive integer");
    }
    return static_cast<int>(v);
  }

  /// `<exact>` or `<intervalStart>`/`<intervalEnd>`.
  Interval value(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    if (pugi::xml_node e = n.child("exact")) {
      const double v = number(e, owner);
      return {v, v};
    }
    pugi::xml_node a = n.child("intervalStart"), b = n.child("intervalEnd");
    if (!a || !b) fail(n, owner, "<" + std::string(n.name()) + "> has neither <exact> nor <intervalStart>/<intervalEnd>");
    const Interval i{number(a, owner), number(b, owner)};
    if (i.lo > i.hi) fail(n, owner, "<" + std::string(n.name()) + "> interval start is after its end");
    return i;
  }
  double exact(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    const Interval i = value(n, owner);
    if (i.lo != i.hi) fail(n, owner, "<" + std::string(n.name()) + "> must be exact here, not an interval");
    return i.lo;
  }
  int exact_step(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    pugi::xml_node e = n.child("exact");
    if (!e) fail(n, owner, "<" + std::string(n.name()) + "> must be an exact step here");
    return integer(e, owner);
  }

  Vec2 point(const pugi::xml_node& p, const pugi::xml_node& owner) const {
    return {number(child(p, "x", owner), owner), number(child(p, "y", owner), owner)};
  }
  Polyline points(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    Polyline out;
    for (pugi::xml_node p : n.children("point")) out.push_back(point(p, owner));
    return out;
  }

  Shape shape(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    Shape s;
    for (pugi::xml_node e : n.children()) {
      if (e.type() != pugi::node_element) continue;
      ShapeElement el;
      const std::string name = e.name();
      if (name == "rectangle") {
        el.kind = ShapeElement::Kind::kRectangle;
        el.length = number(child(e, "length", owner), owner);
        el.width = number(child(e, "width", owner), owner);
        if (pugi::xml_node o = e.child("orientation")) el.orientation = number(o, owner);
        if (pugi::xml_node c = e.child("center")) el.center = point(c, owner);
        if (el.length <= 0.0 || el.width <= 0.0) fail(e, owner, "rectangle with a length or width ≤ 0");
      } else if (name == "circle") {
        el.kind = ShapeElement::Kind::kCircle;
        el.radius = number(child(e, "radius", owner), owner);
        if (pugi::xml_node c = e.child("center")) el.center = point(c, owner);
        if (el.radius <= 0.0) fail(e, owner, "circle with a radius ≤ 0");
      } else if (name == "polygon") {
        el.kind = ShapeElement::Kind::kPolygon;
        el.vertices = points(e, owner);
        if (el.vertices.size() < 3) fail(e, owner, "polygon with fewer than 3 points");
      } else {
        fail(e, owner, "unknown shape <" + name + ">");
      }
      s.push_back(std::move(el));
    }
    if (s.empty()) fail(n, owner, "empty <" + std::string(n.name()) + ">");
    return s;
  }

  /// A state whose position is a point (initial states, trajectory states).
  CrState state(const pugi::xml_node& n, const pugi::xml_node& owner) const {
    CrState s;
    pugi::xml_node pos = child(n, "position", owner);
    pugi::xml_node pt = pos.child("point");
    if (!pt) fail(pos, owner, "position must be a point here");
    s.position = point(pt, owner);
    s.orientation = exact(child(n, "orientation", owner), owner);
    s.time = exact_step(child(n, "time", owner), owner);
    if (pugi::xml_node v = n.child("velocity")) {
      s.velocity = exact(v, owner);
      s.has_velocity = true;
    }
    if (pugi::xml_node a = n.child("acceleration")) {
      s.acceleration = exact(a, owner);
      s.has_acceleration = true;
    }
    if (pugi::xml_node r = n.child("yawRate")) s.yaw_rate = exact(r, owner);
    if (pugi::xml_node b = n.child("slipAngle")) s.slip_angle = exact(b, owner);
    return s;
  }

 private:
  LineTable lines_;
  std::string source_;
  std::vector<std::string> warnings_;
};

bool one_of(const std::string& v, std::initializer_list<const char*> list) {
  for (const char* x : list) {
    if (v == x) return true;
  }
  return false;
}

}  // namespace

Scenario import_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImportError(path + ": cannot be read");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw ImportError(path + ": read error");
  return import_text(buf.str(), path);
}

Scenario import_text(const std::string& text, const std::string& source) {
  Reader r(text, source);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) {
    throw ImportError(source + ":" + std::to_string(LineTable(text).line_of(parsed.offset)) +
                      ": not well-formed XML: " + parsed.description());
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string(root.name()) != "commonRoad") {
    r.fail(root, root, "the root element is <" + std::string(root.name()) + ">, not <commonRoad>");
  }
  Scenario sc;
  sc.file = source;
  for (const char* a : {"commonRoadVersion", "benchmarkID", "timeStepSize"}) {
    if (!root.attribute(a)) r.fail(root, root, std::string("missing attribute ") + a);
  }
  sc.version = root.attribute("commonRoadVersion").value();
  if (sc.version == "2018b") {
    r.fail(root, root, "commonRoadVersion 2018b is the older, different layout; only 2020a is read");
  }
  if (sc.version != "2020a") r.fail(root, root, "commonRoadVersion '" + sc.version + "' is not supported (2020a only)");
  sc.benchmark_id = root.attribute("benchmarkID").value();
  {
    // [C-]CCC_Map-...: the country code is the three letters before the first '_'.
    std::string id = sc.benchmark_id;
    if (id.rfind("C-", 0) == 0) id = id.substr(2);
    const std::size_t us = id.find('_');
    sc.country = us == std::string::npos ? "" : id.substr(0, us);
  }
  {
    const std::string dt = root.attribute("timeStepSize").value();
    char* end = nullptr;
    sc.dt = std::strtod(dt.c_str(), &end);
    if (dt.empty() || *end != '\0' || !std::isfinite(sc.dt) || sc.dt <= 0.0) {
      r.fail(root, root, "timeStepSize '" + dt + "' is not a positive number");
    }
  }

  std::map<int, pugi::xml_node> ids;  // every id of the file, for uniqueness
  auto claim = [&](const pugi::xml_node& n) {
    const int id = r.id(n);
    const auto [it, fresh] = ids.emplace(id, n);
    if (!fresh) r.fail(n, n, "id " + std::to_string(id) + " is already used at line " + std::to_string(r.line(it->second)));
    return id;
  };

  // Lanelets first: everything else refers to them.
  struct LaneletRefs {
    pugi::xml_node node;
    std::vector<std::pair<pugi::xml_node, int>> links;  // (node of the ref, id)
  };
  std::vector<LaneletRefs> lanelet_refs;
  std::vector<std::pair<pugi::xml_node, int>> sign_refs, light_refs;  // from lanelets and stop lines
  for (pugi::xml_node n : root.children("lanelet")) {
    CrLanelet l;
    l.id = claim(n);
    l.line = r.line(n);
    LaneletRefs refs{n, {}};
    pugi::xml_node lb = r.child(n, "leftBound", n), rb = r.child(n, "rightBound", n);
    l.left = r.points(lb, n);
    l.right = r.points(rb, n);
    if (l.left.size() < 2) r.fail(lb, n, "leftBound has fewer than 2 points");
    if (l.right.size() < 2) r.fail(rb, n, "rightBound has fewer than 2 points");
    if (l.left.size() != l.right.size()) {
      r.fail(n, n, "leftBound has " + std::to_string(l.left.size()) + " points, rightBound " +
                       std::to_string(l.right.size()) + " (CommonRoad pairs them into the centre line)");
    }
    if (pugi::xml_node m = lb.child("lineMarking")) l.left_marking = m.text().as_string();
    if (pugi::xml_node m = rb.child("lineMarking")) l.right_marking = m.text().as_string();
    for (pugi::xml_node s : n.children("successor")) {
      l.successors.push_back(r.ref(s, n));
      refs.links.emplace_back(s, l.successors.back());
    }
    for (pugi::xml_node p : n.children("predecessor")) {
      l.predecessors.push_back(r.ref(p, n));
      refs.links.emplace_back(p, l.predecessors.back());
    }
    for (const char* side : {"adjacentLeft", "adjacentRight"}) {
      pugi::xml_node a = n.child(side);
      if (!a) continue;
      if (std::distance(n.children(side).begin(), n.children(side).end()) > 1) r.fail(a, n, std::string("more than one <") + side + ">");
      const std::string dir = a.attribute("drivingDir").value();
      if (dir != "same" && dir != "opposite") r.fail(a, n, "drivingDir '" + dir + "' is neither 'same' nor 'opposite'");
      sim::Neighbour nb{r.ref(a, n), dir == "same"};
      refs.links.emplace_back(a, nb.id);
      (std::string(side) == "adjacentLeft" ? l.adjacent_left : l.adjacent_right) = nb;
    }
    if (pugi::xml_node s = n.child("stopLine")) {
      StopLine stop;
      const Polyline pts = r.points(s, n);
      if (pts.size() == 2) stop.points = std::make_pair(pts[0], pts[1]);
      else if (!pts.empty()) r.fail(s, n, "stopLine has " + std::to_string(pts.size()) + " points (0 or 2)");
      for (pugi::xml_node x : s.children("trafficSignRef")) sign_refs.emplace_back(x, stop.traffic_signs.emplace_back(r.ref(x, n)));
      for (pugi::xml_node x : s.children("trafficLightRef")) light_refs.emplace_back(x, stop.traffic_lights.emplace_back(r.ref(x, n)));
      l.stop_line = stop;
    }
    for (pugi::xml_node t : n.children("laneletType")) l.types.push_back(t.text().as_string());
    if (l.types.empty()) r.fail(n, n, "missing <laneletType>");
    for (pugi::xml_node x : n.children("trafficSignRef")) sign_refs.emplace_back(x, l.traffic_signs.emplace_back(r.ref(x, n)));
    for (pugi::xml_node x : n.children("trafficLightRef")) light_refs.emplace_back(x, l.traffic_lights.emplace_back(r.ref(x, n)));
    sc.lanelets.push_back(std::move(l));
    lanelet_refs.push_back(std::move(refs));
  }
  if (sc.lanelets.empty()) r.fail(root, root, "no <lanelet>");

  for (pugi::xml_node n : root.children("trafficSign")) {
    TrafficSign s;
    s.id = claim(n);
    s.line = r.line(n);
    for (pugi::xml_node e : n.children("trafficSignElement")) {
      TrafficSignElement el;
      el.sign_id = r.child(e, "trafficSignID", n).text().as_string();
      for (pugi::xml_node v : e.children("additionalValue")) el.values.push_back(v.text().as_string());
      s.elements.push_back(std::move(el));
    }
    if (s.elements.empty()) r.fail(n, n, "missing <trafficSignElement>");
    if (pugi::xml_node p = n.child("position")) s.position = r.point(r.child(p, "point", n), n);
    s.is_virtual = std::string(n.child("virtual").text().as_string()) == "true";
    if (s.speed_limit() == std::nullopt) {
      for (const TrafficSignElement& e : s.elements) {
        if ((e.sign_id == "274" || e.sign_id == "R2-1")) r.fail(n, n, "speed-limit sign without a positive speed value");
      }
    }
    sc.signs.push_back(std::move(s));
  }
  for (pugi::xml_node n : root.children("trafficLight")) {
    TrafficLight t;
    t.id = claim(n);
    t.line = r.line(n);
    pugi::xml_node c = r.child(n, "cycle", n);
    for (pugi::xml_node e : c.children("cycleElement")) {
      TrafficLightPhase p;
      p.duration = r.integer(r.child(e, "duration", n), n);
      p.color = r.child(e, "color", n).text().as_string();
      if (p.duration <= 0) r.fail(e, n, "cycleElement with a duration ≤ 0");
      if (!one_of(p.color, {"red", "redYellow", "green", "yellow", "inactive"})) r.fail(e, n, "unknown color '" + p.color + "'");
      t.cycle.push_back(p);
    }
    if (t.cycle.empty()) r.fail(c, n, "cycle without <cycleElement>");
    if (pugi::xml_node o = c.child("timeOffset")) t.time_offset = r.integer(o, n);
    if (pugi::xml_node d = n.child("direction")) t.direction = d.text().as_string();
    if (pugi::xml_node a = n.child("active")) t.active = std::string(a.text().as_string()) != "false";
    sc.lights.push_back(std::move(t));
  }
  for (pugi::xml_node n : root.children("intersection")) {
    claim(n);
    for (pugi::xml_node inc : n.children("incoming")) {
      claim(inc);
      for (const char* k : {"incomingLanelet", "successorsRight", "successorsStraight", "successorsLeft"}) {
        for (pugi::xml_node x : inc.children(k)) {
          const int id = r.ref(x, inc);
          if (!sc.find_lanelet(id)) r.fail(x, inc, std::string("<") + k + "> names lanelet " + std::to_string(id) + ", which the file does not have");
        }
      }
    }
    ++sc.intersections;
  }

  // Obstacles.
  const std::set<std::string> dynamic_types{"unknown", "car", "truck", "bus", "motorcycle", "bicycle",
                                            "pedestrian", "priorityVehicle", "train", "taxi"};
  for (pugi::xml_node n : root.children("dynamicObstacle")) {
    Obstacle o;
    o.id = claim(n);
    o.line = r.line(n);
    o.type = r.child(n, "type", n).text().as_string();
    if (!dynamic_types.count(o.type)) r.fail(n.child("type"), n, "unknown type '" + o.type + "'");
    o.shape = r.shape(r.child(n, "shape", n), n);
    o.states.push_back(r.state(r.child(n, "initialState", n), n));
    if (o.states[0].time < 0) r.fail(n.child("initialState"), n, "initial time is negative");
    if (o.states[0].time > 0) {
      r.warn(n, "dynamicObstacle " + std::to_string(o.id) + " enters late, at step " + std::to_string(o.states[0].time) +
                    " (outside the strict XSD; present from then on)");
    }
    if (n.child("occupancySet")) r.fail(n.child("occupancySet"), n, "occupancySet predictions are not supported (trajectories only)");
    pugi::xml_node traj = n.child("trajectory");
    if (!traj) r.fail(n, n, "missing <trajectory>");
    for (pugi::xml_node s : traj.children("state")) {
      CrState st = r.state(s, n);
      if (st.time != o.states.back().time + 1) {
        r.fail(s, n, "trajectory state at step " + std::to_string(st.time) + " follows step " +
                         std::to_string(o.states.back().time) + " (steps must be consecutive)");
      }
      o.states.push_back(st);
    }
    if (o.states.size() < 2) r.fail(traj, n, "trajectory without <state>");
    sc.obstacles.push_back(std::move(o));
  }
  const std::set<std::string> static_types{"unknown", "parkedVehicle", "constructionZone", "roadBoundary",
                                           "car", "truck", "bus", "building", "pillar", "median_strip"};
  for (pugi::xml_node n : root.children("staticObstacle")) {
    Obstacle o;
    o.id = claim(n);
    o.line = r.line(n);
    o.is_static = true;
    o.type = r.child(n, "type", n).text().as_string();
    if (!static_types.count(o.type)) r.fail(n.child("type"), n, "unknown type '" + o.type + "'");
    o.shape = r.shape(r.child(n, "shape", n), n);
    o.states.push_back(r.state(r.child(n, "initialState", n), n));
    sc.obstacles.push_back(std::move(o));
  }
  for (const char* skipped : {"environmentObstacle", "phantomObstacle"}) {
    for (pugi::xml_node n : root.children(skipped)) {
      claim(n);
      r.warn(n, std::string(skipped) + " " + n.attribute("id").value() +
                    " not imported (not part of CommonRoad's collision check)");
    }
  }

  // Planning problems.
  for (pugi::xml_node n : root.children("planningProblem")) {
    PlanningProblem p;
    p.id = claim(n);
    p.line = r.line(n);
    pugi::xml_node init = r.child(n, "initialState", n);
    p.initial = r.state(init, n);
    if (!p.initial.has_velocity) r.fail(init, n, "initialState without <velocity>");
    if (!init.child("yawRate")) r.fail(init, n, "initialState without <yawRate>");
    if (!init.child("slipAngle")) r.fail(init, n, "initialState without <slipAngle>");
    for (pugi::xml_node g : n.children("goalState")) {
      GoalState goal;
      goal.time = r.value(r.child(g, "time", n), n);
      if (goal.time.lo != std::floor(goal.time.lo) || goal.time.hi != std::floor(goal.time.hi)) {
        r.fail(g.child("time"), n, "goal time is not an interval of whole steps");
      }
      if (pugi::xml_node v = g.child("velocity")) goal.velocity = r.value(v, n);
      if (pugi::xml_node o = g.child("orientation")) {
        goal.orientation = r.value(o, n);
        if (goal.orientation->hi - goal.orientation->lo >= M_PI) r.fail(o, n, "goal orientation interval is π wide or wider");
      }
      if (pugi::xml_node pos = g.child("position")) {
        for (pugi::xml_node x : pos.children("lanelet")) {
          const int id = r.ref(x, n);
          if (!sc.find_lanelet(id)) r.fail(x, n, "goal lanelet " + std::to_string(id) + " is not in the file");
          goal.position_lanelets.push_back(id);
        }
        if (goal.position_lanelets.empty()) {
          if (pos.child("point")) r.fail(pos, n, "a goal position must be an area (rectangle, circle, polygon or lanelets), not a point");
          goal.position_shapes = r.shape(pos, n);
        }
      }
      p.goals.push_back(std::move(goal));
    }
    if (p.goals.empty()) r.fail(n, n, "missing <goalState>");
    sc.problems.push_back(std::move(p));
  }
  if (sc.problems.empty()) r.fail(root, root, "no <planningProblem>");

  // References, now that every element is read.
  for (const LaneletRefs& lr : lanelet_refs) {
    for (const auto& [node, id] : lr.links) {
      if (!sc.find_lanelet(id)) {
        r.fail(node, lr.node, "<" + std::string(node.name()) + "> names lanelet " + std::to_string(id) + ", which the file does not have");
      }
    }
  }
  for (const auto& [node, id] : sign_refs) {
    if (!sc.find_sign(id)) r.fail(node, node.parent().name() == std::string("stopLine") ? node.parent().parent() : node.parent(),
                                  "trafficSignRef names sign " + std::to_string(id) + ", which the file does not have");
  }
  for (const auto& [node, id] : light_refs) {
    if (!sc.find_light(id)) r.fail(node, node.parent().name() == std::string("stopLine") ? node.parent().parent() : node.parent(),
                                   "trafficLightRef names light " + std::to_string(id) + ", which the file does not have");
  }
  // Predecessors must mirror successors; a file that disagrees is read as written, with a warning.
  for (const CrLanelet& l : sc.lanelets) {
    for (int s : l.successors) {
      const CrLanelet& next = sc.lanelet(s);
      if (std::find(next.predecessors.begin(), next.predecessors.end(), l.id) == next.predecessors.end()) {
        sc.warnings.push_back(source + ":" + std::to_string(next.line) + ": lanelet " + std::to_string(next.id) +
                              " does not list " + std::to_string(l.id) + " as predecessor, which lists it as successor");
      }
    }
  }

  const std::set<std::string> known{"location", "scenarioTags", "lanelet", "trafficSign", "trafficLight", "intersection",
                                    "staticObstacle", "dynamicObstacle", "phantomObstacle", "environmentObstacle",
                                    "planningProblem"};
  for (pugi::xml_node n : root.children()) {
    if (n.type() == pugi::node_element && !known.count(n.name())) r.warn(n, "unknown element <" + std::string(n.name()) + "> ignored");
  }
  for (std::string& w : r.take_warnings()) sc.warnings.push_back(std::move(w));
  return sc;
}

}  // namespace mpcb::commonroad

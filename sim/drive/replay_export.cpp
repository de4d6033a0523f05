#include "sim/drive/replay_export.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/road/scenario_road.hpp"

namespace mpcb::sim {

namespace {

using nlohmann::json;

/// Values rounded to millimetres / milliradians keep the replay small.
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

json points(const Polyline& line) { return replay_points(line); }

json box(double x0, double x1, double y0, double y1) {
  return json::array({{r3(x0), r3(y0)}, {r3(x1), r3(y0)}, {r3(x1), r3(y1)}, {r3(x0), r3(y1)}});
}

json map_json(const DriveLog& log, const Scenario& sc) {
  const ScenarioRoad road = build_road(sc);
  json lanes = json::array();
  for (const Lanelet& l : road.map.lanelets()) {
    lanes.push_back({{"id", std::to_string(l.id)},
                     {"left", points(l.left)},
                     {"right", points(l.right)},
                     {"centre", points(l.centre_line())}});
  }
  json drivable = json::array();
  for (const Polygon& p : log.road) drivable.push_back(points(p.vertices));
  json crosswalks = json::array(), stop_lines = json::array();
  if (sc.kind == ScenarioKind::kTI) {
    const TiSettings& ti = sc.ti();
    const double x = 0.5 * ti.junction_size + ti.crosswalk_distance;
    crosswalks.push_back(box(x - 0.5 * ti.crosswalk_width, x + 0.5 * ti.crosswalk_width,
                             -ti.lane_width, ti.lane_width));
  }
  if (sc.kind == ScenarioKind::kSD) {
    const SdSettings& sd = sc.sd();
    stop_lines.push_back(json::array({{sd.stop_line, -0.5 * sd.road_width}, {sd.stop_line, 0.5 * sd.road_width}}));
  }
  return {{"lanes", lanes},
          {"drivable", drivable},
          {"crosswalks", crosswalks},
          {"stop_lines", stop_lines},
          {"reference_path", points(log.ego_path)}};
}

}  // namespace

json replay_points(const Polyline& line) {
  json a = json::array();
  for (const Vec2& p : line) a.push_back({r3(p.x()), r3(p.y())});
  return a;
}

int frame_stride(const DriveLog& log, double frame_period) {
  return std::max(1, static_cast<int>(std::lround(frame_period / log.control_period)));
}

json replay_frames(const DriveLog& log, double frame_period, const ReplayFrameOptions& options) {
  const int every = frame_stride(log, frame_period);
  json frames = json::array();
  std::size_t next_prediction = 0;
  for (std::size_t i = 0; i < log.cycles.size(); i += static_cast<std::size_t>(every)) {
    const CycleRecord& c = log.cycles[i];
    // Cycles of this frame's period on the fallback: short stretches must not vanish between
    // frames.
    int fallback = 0;
    const char* fallback_kind = "";  // the last one of the period
    for (std::size_t k = i; k < std::min(i + static_cast<std::size_t>(every), log.cycles.size()); ++k) {
      if (log.cycles[k].status == ControlStatus::kOk) continue;
      ++fallback;
      fallback_kind = log.cycles[k].fallback;
    }
    json ag = json::array();
    for (std::size_t k = 0; k < c.agents.size() && k < log.agents.size(); ++k) {
      if (options.present && !options.present(k, c.time)) continue;
      const AgentState& s = c.agents[k];
      ag.push_back({{"id", log.agents[k].id},
                    {"x", r3(s.position.x())},
                    {"y", r3(s.position.y())},
                    {"yaw", r3(s.yaw)}});
    }
    // The latest prediction at or before this frame.
    while (next_prediction + 1 < log.predictions.size() &&
           log.predictions[next_prediction + 1].time <= c.time + 1e-9) {
      ++next_prediction;
    }
    json predicted = json::object();
    if (next_prediction < log.predictions.size() && log.predictions[next_prediction].time <= c.time + 1e-9) {
      const PredictionRecord& p = log.predictions[next_prediction];
      for (std::size_t k = 0; k < p.trajectories.size() && k < p.world.size(); ++k) {
        predicted[p.trajectories[k].name] = points(p.world[k]);
      }
    }
    json frame = {{"t", r3(c.time)},
                  {"ego",
                   {{"x", r3(c.ego.x)},
                    {"y", r3(c.ego.y)},
                    {"yaw", r3(c.ego.yaw)},
                    {"v", r3(c.ego.v)},
                    {"delta", r3(c.ego.delta)},
                    {"a", r3(c.ego.a)}}},
                  {"agents", ag},
                  {"predicted", predicted},
                  {"primitives", c.primitive_set},
                  {"nx", c.state_dimension},
                  {"ddelta", c.ddelta},
                  {"da", c.da},
                  {"residual", c.residual},
                  {"build_ms", c.build_time * 1e3},
                  {"solve_ms", c.solve_time * 1e3},
                  {"evaluations", c.evaluations},
                  {"fallback", fallback},
                  {"fallback_kind", fallback_kind}};
    if (options.extra) options.extra(c, frame);
    frames.push_back(std::move(frame));
  }
  return frames;
}

json replay_json(const DriveLog& log, const Scenario& sc, double frame_period) {
  json agents = json::array();
  for (const AgentInfo& a : log.agents) {
    agents.push_back({{"id", a.id}, {"kind", to_string(a.kind)}, {"length", a.length}, {"width", a.width}});
  }
  const json frames = replay_frames(log, frame_period);
  const int every = frame_stride(log, frame_period);
  return {{"scenario", sc.name},
          {"seed", log.seed},
          {"outcome", log.success ? std::string("success") : log.reason},
          {"frame_dt", every * log.control_period},
          {"engage_ms", log.engage_time * 1e3},
          {"map", map_json(log, sc)},
          {"ego", {{"length", sc.ego_vehicle.length}, {"width", sc.ego_vehicle.width}}},
          {"agents", agents},
          {"frames", frames}};
}

}  // namespace mpcb::sim

#include "sim/drive/drive_log.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mpcb::sim {

namespace {

using nlohmann::json;

const char* to_string(builder::LateralTask t) {
  switch (t) {
    case builder::LateralTask::kLaneKeep: return "LK";
    case builder::LateralTask::kLaneChange: return "LC";
    case builder::LateralTask::kAvoid: return "Avoid";
  }
  return "?";
}
const char* to_string(builder::LongitudinalTask t) {
  switch (t) {
    case builder::LongitudinalTask::kConstantSpeed: return "CS";
    case builder::LongitudinalTask::kAdaptiveCruise: return "ACC";
    case builder::LongitudinalTask::kStop: return "Stop";
  }
  return "?";
}

json points(const std::vector<Vec2>& pts) {
  json a = json::array();
  for (const Vec2& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

json ego_json(const PlantState& e) {
  return {e.x, e.y, e.yaw, e.v, e.vy, e.yaw_rate, e.a, e.delta};
}

json task_json(const builder::TaskCommand& t) {
  json j = {{"lateral", to_string(t.lateral)}, {"d_ref", t.d_ref},
            {"longitudinal", to_string(t.longitudinal)}, {"v_ref", t.v_ref}};
  if (t.lateral == builder::LateralTask::kAvoid) j["avoid_id"] = t.avoid_id;
  if (t.longitudinal == builder::LongitudinalTask::kAdaptiveCruise) {
    j["lead_id"] = t.lead_id;
    j["gap"] = t.gap;
  }
  if (t.longitudinal == builder::LongitudinalTask::kStop) j["s_stop"] = t.s_stop;
  return j;
}

}  // namespace

const char* to_string(ControlStatus s) {
  switch (s) {
    case ControlStatus::kOk: return "ok";
    case ControlStatus::kFallback: return "fallback";
    case ControlStatus::kFailed: return "failed";
  }
  return "?";
}

json to_json(const DriveLog& log) {
  json j;
  j["format"] = "mpcb-drive-log/1";
  j["scenario"] = log.scenario;
  j["kind"] = to_string(log.kind);
  j["seed"] = log.seed;
  j["control_period"] = log.control_period;
  j["result"] = {{"success", log.success}, {"reason", log.reason}, {"end_time", log.end_time},
                 {"final_ego", ego_json(log.final_ego)}};
  json road = json::array();
  for (const Polygon& p : log.road) road.push_back(points(p.vertices));
  j["road"] = road;
  j["ego_path"] = points(log.ego_path);
  j["ego_fields"] = {"x", "y", "yaw", "v", "vy", "yaw_rate", "a", "delta"};
  j["agent_fields"] = {"x", "y", "yaw", "vx", "vy"};
  json agents = json::array();
  for (const AgentInfo& a : log.agents) {
    agents.push_back({{"id", a.id}, {"kind", to_string(a.kind)}, {"length", a.length}, {"width", a.width}});
  }
  j["agents"] = agents;
  json cycles = json::array();
  for (const CycleRecord& c : log.cycles) {
    json ag = json::array();
    for (const AgentState& s : c.agents) {
      ag.push_back({s.position.x(), s.position.y(), s.yaw, s.velocity.x(), s.velocity.y()});
    }
    cycles.push_back({{"t", c.time},
                      {"ego", ego_json(c.ego)},
                      {"agents", ag},
                      {"task", task_json(c.task)},
                      {"u", {c.ddelta, c.da}},
                      {"cmd", {c.delta_cmd, c.a_cmd}},
                      {"status", to_string(c.status)},
                      {"primitive_set", c.primitive_set},
                      {"state_dim", c.state_dimension},
                      {"build_time", c.build_time},
                      {"solve_time", c.solve_time},
                      {"evaluations", c.evaluations},
                      {"residual", c.residual}});
  }
  j["cycles"] = cycles;
  json preds = json::array();
  for (const PredictionRecord& p : log.predictions) {
    json trajs = json::array();
    for (std::size_t i = 0; i < p.trajectories.size(); ++i) {
      trajs.push_back({{"name", p.trajectories[i].name},
                       {"s", p.trajectories[i].s},
                       {"d", p.trajectories[i].d},
                       {"xy", points(p.world[i])}});
    }
    preds.push_back({{"t", p.time}, {"dt", p.dt}, {"trajectories", trajs}});
  }
  j["predictions"] = preds;
  return j;
}

void record_cycle(DriveLog& log, const World& w, const builder::TaskCommand& task,
                  const ControlOutput& out, double delta_cmd, double a_cmd, int prediction_every,
                  long cycle) {
  CycleRecord c;
  c.time = w.time;
  c.ego = w.ego;
  for (const Agent& a : w.agents) c.agents.push_back(a.state_at(w.time));
  c.task = task;
  c.ddelta = out.ddelta;
  c.da = out.da;
  c.delta_cmd = delta_cmd;
  c.a_cmd = a_cmd;
  c.status = out.status;
  c.fallback = out.fallback;
  c.primitive_set = out.primitive_set;
  c.state_dimension = out.state_dimension;
  c.build_time = out.build_time;
  c.solve_time = out.solve_time;
  c.residual = out.residual;
  c.evaluations = out.evaluations;
  log.cycles.push_back(std::move(c));
  if (prediction_every <= 0 || cycle % prediction_every != 0 || out.predictions.empty()) return;
  PredictionRecord p;
  p.time = w.time;
  p.dt = out.prediction_dt;
  p.trajectories = out.predictions;
  const ReferencePath& path = *w.road->ego_path;
  for (const PredictedTrajectory& t : out.predictions) {
    Polyline xy;
    for (std::size_t i = 0; i < std::min(t.s.size(), t.d.size()); ++i) {
      xy.push_back(path.point(t.s[i]) + t.d[i] * path.normal(t.s[i]));
    }
    p.world.push_back(std::move(xy));
  }
  log.predictions.push_back(std::move(p));
}

void write_json(const DriveLog& log, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("[mpcb::sim::write_json] cannot write " + path);
  out << to_json(log).dump();
}

}  // namespace mpcb::sim

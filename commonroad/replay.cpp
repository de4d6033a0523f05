#include "commonroad/replay.hpp"

#include <algorithm>
#include <cmath>

#include "commonroad/recorded_agents.hpp"

namespace mpcb::commonroad {

namespace {

using nlohmann::json;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

json points(const Polyline& line) {
  json a = json::array();
  for (const Vec2& p : line) a.push_back({r3(p.x()), r3(p.y())});
  return a;
}

}  // namespace

json replay_json(const Scenario& sc, const DriveOutcome& d, const std::string& name, std::int64_t seed,
                 const std::set<int>& excluded, double frame_period) {
  const sim::DriveLog& log = d.log;
  json lanes = json::array(), stop_lines = json::array(), drivable = json::array();
  for (const CrLanelet& l : sc.lanelets) {
    Polyline ring = l.right;
    ring.insert(ring.end(), l.left.rbegin(), l.left.rend());
    drivable.push_back(points(ring));
    lanes.push_back({{"id", std::to_string(l.id)}, {"left", points(l.left)}, {"right", points(l.right)}, {"centre", points(l.centre_line())}});
    if (l.stop_line) {
      const auto ends = l.stop_line->points ? *l.stop_line->points : std::make_pair(l.left.back(), l.right.back());
      stop_lines.push_back(points({ends.first, ends.second}));
    }
  }
  const std::vector<sim::Agent> agents = make_agents(sc, excluded);
  json agent_list = json::array();
  for (const sim::AgentInfo& a : log.agents) {
    agent_list.push_back({{"id", a.id}, {"kind", sim::to_string(a.kind)}, {"length", a.length}, {"width", a.width}});
  }
  const int every = std::max(1, static_cast<int>(std::lround(frame_period / log.control_period)));
  json frames = json::array();
  std::size_t next_prediction = 0;
  for (std::size_t i = 0; i < log.cycles.size(); i += static_cast<std::size_t>(every)) {
    const sim::CycleRecord& c = log.cycles[i];
    json ag = json::array();
    for (std::size_t k = 0; k < c.agents.size() && k < agents.size(); ++k) {
      if (!agents[k].present_at(c.time)) continue;
      const sim::AgentState& s = c.agents[k];
      ag.push_back({{"id", agents[k].id}, {"x", r3(s.position.x())}, {"y", r3(s.position.y())}, {"yaw", r3(s.yaw)}});
    }
    while (next_prediction + 1 < log.predictions.size() && log.predictions[next_prediction + 1].time <= c.time + 1e-9) ++next_prediction;
    json predicted = json::object();
    if (next_prediction < log.predictions.size() && log.predictions[next_prediction].time <= c.time + 1e-9) {
      const sim::PredictionRecord& p = log.predictions[next_prediction];
      for (std::size_t k = 0; k < p.trajectories.size() && k < p.world.size(); ++k) {
        // Blocks are named "ego", "pv/330", ...: the replay keys agents by id.
        std::string key = p.trajectories[k].name;
        const auto slash = key.find('/');
        if (slash != std::string::npos) key = key.substr(slash + 1);
        predicted[key] = points(p.world[k]);
      }
    }
    frames.push_back({{"t", r3(c.time)},
                      {"ego", {{"x", r3(c.ego.x)}, {"y", r3(c.ego.y)}, {"yaw", r3(c.ego.yaw)}, {"v", r3(c.ego.v)},
                               {"delta", r3(c.ego.delta)}, {"a", r3(c.ego.a)}}},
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
                      {"task", {{"longitudinal", c.task.longitudinal == builder::LongitudinalTask::kStop             ? "stop"
                                                 : c.task.longitudinal == builder::LongitudinalTask::kAdaptiveCruise ? "acc"
                                                                                                                     : "cs"},
                                {"v_ref", r3(c.task.v_ref)}, {"lead", c.task.lead_id}, {"s_stop", r3(c.task.s_stop)}}}});
  }
  const VehicleType& type = d.vehicle;
  return {{"scenario", name},
          {"seed", seed},
          {"outcome", d.verdict.valid ? std::string("success") : d.verdict.reason},
          {"frame_dt", every * log.control_period},
          {"engage_ms", d.engage_time * 1e3},
          {"map", {{"lanes", lanes}, {"drivable", drivable}, {"crosswalks", json::array()}, {"stop_lines", stop_lines},
                   {"reference_path", points(log.ego_path)}}},
          {"ego", {{"length", type.length}, {"width", type.width}}},
          {"agents", agent_list},
          {"frames", frames}};
}

json outcome_json(const DriveOutcome& d) {
  const Verdict& v = d.verdict;
  return {{"valid", v.valid},
          {"reason", v.reason},
          {"failing_step", v.failing_step},
          {"goal_reached", v.goal_reached},
          {"goal_step", v.goal_step},
          {"correct_start", v.correct_start},
          {"collision_step", v.collision_step},
          {"collision_with", v.collision_with},
          {"off_road_step", v.off_road_step},
          {"off_road_length", v.off_road_length},
          {"feasible", v.feasibility.feasible},
          {"first_infeasible_step", v.feasibility.first_infeasible},
          {"infeasible_transitions", v.feasibility.infeasible_count},
          {"max_error", {{"x", v.feasibility.max_dx}, {"y", v.feasibility.max_dy}, {"orientation", v.feasibility.max_dpsi}}},
          {"end", d.end},
          {"message", d.message},
          {"steps", d.trajectory.empty() ? 0 : d.trajectory.back().time - d.trajectory.front().time},
          {"last_recorded_step", d.last_recorded_step},
          {"strict_1ms", {{"reason", d.strict_reason}, {"time", d.strict_time}}},
          {"compliance", {{"speeding_s", d.speeding_time}, {"red_light_crossings", d.red_lights}}},
          {"route", d.route.describe()},
          {"cycles", d.cycles},
          {"engage_ms", d.engage_time * 1e3},
          {"mean_cycle_ms", d.cycles ? d.compute_time / d.cycles * 1e3 : 0.0}};
}

}  // namespace mpcb::commonroad

#include "commonroad/replay.hpp"

#include <algorithm>
#include <cmath>

#include "commonroad/recorded_agents.hpp"
#include "sim/drive/replay_export.hpp"

namespace mpcb::commonroad {

namespace {

using nlohmann::json;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

json points(const Polyline& line) { return sim::replay_points(line); }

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
  sim::ReplayFrameOptions frame_options;
  frame_options.present = [&agents](std::size_t k, double t) { return k < agents.size() && agents[k].present_at(t); };
  frame_options.extra = [](const sim::CycleRecord& c, json& frame) {
    const auto kind = c.task.longitudinal;
    frame["task"] = {{"longitudinal", kind == builder::LongitudinalTask::kStop             ? "stop"
                                      : kind == builder::LongitudinalTask::kAdaptiveCruise ? "acc"
                                                                                           : "cs"},
                     {"v_ref", r3(c.task.v_ref)},
                     {"lead", c.task.lead_id},
                     {"s_stop", r3(c.task.s_stop)}};
  };
  const json frames = sim::replay_frames(log, frame_period, frame_options);
  const int every = sim::frame_stride(log, frame_period);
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

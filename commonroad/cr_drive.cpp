#include "commonroad/cr_drive.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "commonroad/recorded_agents.hpp"
#include "sim/drive/observation_builder.hpp"
#include "sim/drive/plant.hpp"
#include "sim/drive/world.hpp"
#include "sim/scenario/success.hpp"

namespace mpcb::commonroad {

KsState ks_state(const sim::PlantState& p, int step, const VehicleType& type) {
  KsState s;
  s.time = step;
  s.x = p.x;
  s.y = p.y;
  s.velocity = p.v;
  s.orientation = p.yaw;
  s.steering = p.v > 1.0 ? std::atan(type.wheelbase() * p.yaw_rate / p.v) : p.delta;
  return s;
}

namespace {

/// Whole multiples: `fine` divides `coarse`.
long ratio(double coarse, double fine, const std::string& what) {
  const long n = std::lround(coarse / fine);
  if (n < 1 || std::fabs(static_cast<double>(n) * fine - coarse) > 1e-9) {
    throw std::runtime_error(what + " " + std::to_string(fine) + " s does not divide " + std::to_string(coarse) + " s");
  }
  return n;
}

sim::PlantState initial_plant_state(const CrState& s) {
  sim::PlantState p;
  p.x = s.position.x();
  p.y = s.position.y();
  p.yaw = s.orientation;
  // The slip angle means nothing at standstill (files record β = 3.1 at 0.01 m/s).
  if (s.velocity > 1.0) {
    p.v = s.velocity * std::cos(s.slip_angle);
    p.vy = s.velocity * std::sin(s.slip_angle);
  } else {
    p.v = std::max(0.0, s.velocity);
  }
  p.yaw_rate = s.yaw_rate;
  p.a = s.has_acceleration ? s.acceleration : 0.0;
  p.delta = 0.0;
  return p;
}

}  // namespace

DriveOutcome drive_problem(const Scenario& sc, const PlanningProblem& pp, sim::Controller& controller,
                           const DriveSettings& st, const std::set<int>& excluded) {
  const VehicleType type = vehicle_type(st.vehicle_type);
  const RoadArea road(sc);
  DriveOutcome out;
  out.vehicle = type;
  out.last_recorded_step = sc.last_recorded_step();
  try {
    out.route = plan_route(sc, road, pp, st.route);
  } catch (const std::runtime_error& e) {
    // Not driven: the written trajectory is the initial state alone.
    out.end = "no_route";
    out.message = e.what();
    out.trajectory.push_back(ks_state(initial_plant_state(pp.initial), pp.initial.time, type));
    out.verdict = judge(sc, road, pp, out.trajectory, type, excluded);
    out.verdict.reason = "no_route";
    return out;
  }
  const std::shared_ptr<sim::ScenarioRoad> ego_road = make_ego_road(sc, out.route, st.reference);
  GoalTask goal_task(sc, road, pp, out.route, *ego_road, st.task);
  goal_task.set_ego_length(type.length);

  const long cycles_per_step = ratio(sc.dt, st.control_period, "the control period");
  const long plant_per_cycle = ratio(st.control_period, st.plant_step, "the plant step");
  int end_step = pp.initial.time;
  for (const GoalState& g : pp.goals) end_step = std::max(end_step, static_cast<int>(g.time.hi));
  end_step = std::min(end_step, pp.initial.time + static_cast<int>(std::floor(st.max_duration / sc.dt + 1e-9)));

  sim::Scenario sim_settings = sim::default_scenario(sim::ScenarioKind::kAL);
  sim_settings.name = sc.benchmark_id;
  sim_settings.simulation.control_period = st.control_period;
  sim_settings.simulation.plant_step = st.plant_step;
  sim_settings.simulation.observation_radius = st.observation_radius;

  sim::World w;
  w.road = ego_road;
  w.ego_params = plant_params(type);
  w.ego = initial_plant_state(pp.initial);
  w.agents = make_agents(sc, excluded);
  w.time = pp.initial.time * sc.dt;
  sim::Plant plant(w.ego_params, w.ego);

  sim::DriveLog& log = out.log;
  if (st.record_log) {
    log.scenario = sc.benchmark_id;
    log.control_period = st.control_period;
    log.road = ego_road->drivable.surfaces();
    log.ego_path = ego_road->ego_path->sample(0.5);
    for (const sim::Agent& a : w.agents) log.agents.push_back({a.id, a.kind, a.length, a.width});
  }

  int step = pp.initial.time;
  out.trajectory.push_back(ks_state(w.ego, step, type));
  // CommonRoad's checks on one written state; true when the drive ends there.
  auto judge_step = [&](const KsState& s) {
    if (goal_reached(sc, road, pp, s)) return out.end = "goal", true;
    if (obstacle_collision(sc, type, s, excluded)) return out.end = "collision", true;
    if (!road.contains({Vec2(s.x, s.y), s.orientation, type.length, type.width})) return out.end = "off_road", true;
    if (s.time >= end_step) return out.end = "time_limit", true;
    return false;
  };
  bool ended = judge_step(out.trajectory.back());
  double prev_front_s = ego_road->ego_path->project(Vec2(w.ego.x, w.ego.y)).s + 0.5 * type.length;

  controller.reset();
  try {
    const auto start = std::chrono::steady_clock::now();
    const builder::Observation obs = sim::observe(sim_settings, w);
    controller.engage(obs, goal_task.command(obs, step));
    out.engage_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } catch (const std::exception& e) {
    out.end = "solver_failure";
    out.message = std::string("controller could not engage: ") + e.what();
    ended = true;
  }
  long cycle_in_step = 0;
  while (!ended) {
    const builder::Observation obs = sim::observe(sim_settings, w);
    const builder::TaskCommand task = goal_task.command(obs, step);
    sim::ControlOutput c;
    try {
      c = controller.step(obs, task);
    } catch (const std::exception& e) {
      out.end = "solver_failure";
      out.message = std::string("controller threw: ") + e.what();
      break;
    }
    ++out.cycles;
    out.compute_time += c.build_time + c.solve_time;
    const double delta_cmd = obs.ego.delta + c.ddelta * st.control_period;
    const double a_cmd = obs.ego.a + c.da * st.control_period;
    if (st.record_log) {
      sim::record_cycle(log, w, task, c, delta_cmd, a_cmd, st.prediction_log_every, out.cycles - 1);
    }
    if (c.status == sim::ControlStatus::kFailed || !std::isfinite(c.ddelta) || !std::isfinite(c.da)) {
      out.end = "solver_failure";
      out.message = c.message.empty() ? "controller failed or returned a non-finite input" : c.message;
      break;
    }
    plant.set_command(delta_cmd, a_cmd, st.control_period);
    for (long j = 0; j < plant_per_cycle; ++j) {
      plant.step(st.plant_step);
      w.ego = plant.state();
      w.time += st.plant_step;
      if (!w.ego.finite()) break;
      if (out.strict_reason.empty()) {
        if (const auto i = sim::first_collision(w)) {
          out.strict_reason = "collision:" + w.agents[*i].name();
        } else if (sim::off_road(w)) {
          out.strict_reason = "off_road";
        }
        if (!out.strict_reason.empty()) out.strict_time = w.time;
      }
      const double s_now = ego_road->ego_path->project(Vec2(w.ego.x, w.ego.y)).s;
      if (w.ego.v > goal_task.speed_limit(s_now).value_or(1e9) + 0.5) out.speeding_time += st.plant_step;
    }
    if (!w.ego.finite()) {
      out.end = "solver_failure";
      out.message = "the plant state became non-finite";
      break;
    }
    if (++cycle_in_step < cycles_per_step) continue;
    cycle_in_step = 0;
    ++step;
    // Keep the world clock on the file's grid (no drift from summing plant steps).
    w.time = step * sc.dt;
    out.trajectory.push_back(ks_state(w.ego, step, type));
    const double front_s = ego_road->ego_path->project(Vec2(w.ego.x, w.ego.y)).s + 0.5 * type.length;
    for (const PathStopLine& line : goal_task.stop_lines()) {
      if (prev_front_s < line.s && front_s >= line.s) {
        for (int id : line.lights) {
          const TrafficLight* light = sc.find_light(id);
          if (light && light->color_at(step) == "red") out.red_lights.push_back("light " + std::to_string(id) + " at step " + std::to_string(step));
        }
      }
    }
    prev_front_s = front_s;
    ended = judge_step(out.trajectory.back());
  }
  out.verdict = judge(sc, road, pp, out.trajectory, type, excluded);
  if (st.record_log) {
    log.final_ego = w.ego;
    log.success = out.verdict.valid;
    log.reason = out.verdict.reason;
    log.end_time = w.time;
    log.engage_time = out.engage_time;
  }
  return out;
}

}  // namespace mpcb::commonroad

#include "sim/drive/drive_runner.hpp"

#include <chrono>
#include <cmath>

#include "sim/scenario/behaviour.hpp"
#include "sim/drive/observation_builder.hpp"
#include "sim/scenario/spawner.hpp"
#include "sim/scenario/success.hpp"

namespace mpcb::sim {

DriveResult run_drive(const Scenario& sc, std::uint64_t seed, Controller& controller) {
  return run_drive(sc, seed, controller, DriveOptions{});
}

DriveResult run_drive(const Scenario& sc, std::uint64_t seed, Controller& controller,
                      const DriveOptions& options) {
  World w = spawn(sc, seed);
  Plant plant(sc.ego_vehicle, w.ego);
  w.ego = plant.state();
  std::unique_ptr<TaskScript> script = make_task_script(sc);
  EndMonitor monitor(sc);
  const double period = sc.simulation.control_period, dt = sc.simulation.plant_step;
  const long steps_per_cycle = std::lround(period / dt);

  DriveResult result;
  result.seed = seed;
  DriveLog& log = result.log;
  if (options.record_log) {
    log.scenario = sc.name;
    log.kind = sc.kind;
    log.seed = seed;
    log.control_period = period;
    log.road = w.road->drivable.surfaces();
    log.ego_path = w.road->ego_path->sample(0.5);
    for (const Agent& a : w.agents) log.agents.push_back({a.id, a.kind, a.length, a.width});
  }

  controller.reset();
  {
    // The cold start, before the clock: the controller initialises on the first observation.
    const auto start = std::chrono::steady_clock::now();
    try {
      controller.engage(observe(sc, w), script->command(w));
    } catch (const std::exception& e) {
      result.success = false;
      result.reason = "solver_failure";
      result.message = std::string("controller could not engage: ") + e.what();
      return result;
    }
    result.engage_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Outcome outcome = monitor.check(w, 0.0);
  long step = 0;
  auto fail = [&](const std::string& message) {
    outcome.ended = true;
    outcome.success = false;
    outcome.reason = "solver_failure";
    result.message = message;
  };
  while (!outcome.ended) {
    const builder::Observation obs = observe(sc, w);
    const builder::TaskCommand task = script->command(w);
    ControlOutput out;
    try {
      out = controller.step(obs, task);
    } catch (const std::exception& e) {
      fail(std::string("controller threw: ") + e.what());
      break;
    }
    const double delta_cmd = obs.ego.delta + out.ddelta * period;
    const double a_cmd = obs.ego.a + out.da * period;
    if (options.record_log) {
      record_cycle(log, w, task, out, delta_cmd, a_cmd, sc.simulation.prediction_log_every, result.cycles);
    }
    ++result.cycles;
    if (out.status == ControlStatus::kFailed) {
      fail("controller reported failure" + (out.message.empty() ? "" : ": " + out.message));
      break;
    }
    if (!std::isfinite(out.ddelta) || !std::isfinite(out.da) || !std::isfinite(out.residual) ||
        !std::isfinite(out.build_time) || !std::isfinite(out.solve_time)) {
      fail("controller returned a non-finite value");
      break;
    }
    plant.set_command(delta_cmd, a_cmd, period);
    for (long j = 0; j < steps_per_cycle && !outcome.ended; ++j) {
      plant.step(dt);
      ++step;
      w.ego = plant.state();
      w.time = static_cast<double>(step) * dt;
      if (!w.ego.finite()) {
        fail("the plant state became non-finite");
        break;
      }
      outcome = monitor.check(w, dt);
    }
    if (options.on_cycle && !outcome.ended && !options.on_cycle(w.time)) {
      throw DriveAbandoned(sc.name + " seed " + std::to_string(seed) + " abandoned at t = " +
                           std::to_string(w.time) + " s");
    }
  }
  result.success = outcome.success;
  result.reason = outcome.reason;
  result.agent_id = outcome.agent_id;
  result.end_time = w.time;
  if (options.record_log) {
    log.final_ego = w.ego;
    log.success = result.success;
    log.reason = result.reason;
    log.end_time = w.time;
    log.engage_time = result.engage_time;
  }
  return result;
}

}  // namespace mpcb::sim

#pragma once
/// One closed-loop drive of a CommonRoad planning problem: the ego (our plant with the vehicle
/// type's geometry and limits, commonroad/vehicle_type.hpp) starts at the problem's initial
/// state; the recorded obstacles replay (commonroad/recorded_agents.hpp); every control period
/// the controller (the MPC Builder with C/GMRES, sim::MpcController) receives the observation
/// of the current states along the route's reference path (sim/drive/observation_builder.hpp) and
/// the task command derived from the goal (commonroad/goal_task.hpp).
///
/// CommonRoad's state k is the plant state at t = k·dt (dt = the file's step; the control period
/// and the plant step must divide it). At each such step the drive is judged as CommonRoad judges
/// it (commonroad/judge.hpp) and ends at the first step that reaches the goal, collides with an
/// obstacle or leaves the road, at the end of the latest goal time interval, at `max_duration`,
/// or when the controller fails. Beside it, after every plant step (1 ms), the project's own
/// stricter checks run (footprints against the interpolated agents, sim::first_collision; the
/// footprint inside the drivable area, sim::off_road): their first failure is recorded, not acted on.

#include <set>
#include <string>
#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "commonroad/goal_task.hpp"
#include "commonroad/judge.hpp"
#include "commonroad/reference_line.hpp"
#include "commonroad/route.hpp"
#include "sim/drive/controller.hpp"
#include "sim/drive/drive_log.hpp"

namespace mpcb::commonroad {

struct DriveSettings {
  int vehicle_type = 2;
  double control_period = 0.01;   ///< [s]
  double plant_step = 0.001;      ///< [s]
  double max_duration = 60.0;     ///< [s] cap on the simulated time
  double observation_radius = 80.0;
  bool record_log = true;
  int prediction_log_every = 10;  ///< cycles between logged predictions (0: none)
  RouteSettings route;
  ReferenceLineSettings reference;
  GoalTaskSettings task;
};

struct DriveOutcome {
  VehicleType vehicle;
  Route route;
  std::vector<KsState> trajectory;  ///< one state per step, from the initial step
  Verdict verdict;                  ///< CommonRoad's, on `trajectory`
  std::string end;                  ///< why the drive ended: "goal", "collision", "off_road", "time_limit", "solver_failure", "no_route"
  std::string message;              ///< the controller's failure message, if any
  std::string strict_reason;        ///< first failure of the 1 ms checks ("" none)
  double strict_time = -1.0;        ///< [s] its time
  int cycles = 0;
  double engage_time = 0.0;         ///< [s]
  double compute_time = 0.0;        ///< [s] build + solve of every cycle
  double speeding_time = 0.0;       ///< [s] above the speed limit of the route's lanelet by > 0.5 m/s
  std::vector<std::string> red_lights;  ///< "light <id> at step k": stop lines crossed at red
  int last_recorded_step = 0;       ///< of the file's traffic
  sim::DriveLog log;
};

/// A problem without a route is not driven (end and verdict reason "no_route", the message
/// says why); periods that do not divide the step throw std::runtime_error; controller failures
/// end the drive with "solver_failure".
DriveOutcome drive_problem(const Scenario& scenario, const PlanningProblem& problem, sim::Controller& controller,
                           const DriveSettings& settings, const std::set<int>& excluded_obstacles = {});

/// The KS state CommonRoad reads for a plant state (position = CG = rear axle + b along the
/// heading; the KS-equivalent steering angle atan(L·r/v), the plant's δ below 1 m/s).
KsState ks_state(const sim::PlantState& state, int step, const VehicleType& type);

}  // namespace mpcb::commonroad

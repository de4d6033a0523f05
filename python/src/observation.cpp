// What the Builder receives every cycle (builder/observation.hpp, builder/task_command.hpp) as
// plain Python classes: keyword construction, fields by attribute. List fields (agents, zones, …)
// are copied in and out: assign a whole list (obs.agents = [...]), appending to obs.agents
// changes a copy.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "builder/observation.hpp"
#include "builder/task_command.hpp"
#include "keyword_init.hpp"

namespace mpcb::python {

namespace py = pybind11;
using namespace builder;

void bind_observation(py::module_& m) {
  py::enum_<AgentKind>(m, "AgentKind")
      .value("VEHICLE", AgentKind::kVehicle)
      .value("PEDESTRIAN", AgentKind::kPedestrian)
      .value("OBSTACLE", AgentKind::kObstacle);
  py::enum_<LateralTask>(m, "LateralTask")
      .value("LANE_KEEP", LateralTask::kLaneKeep)
      .value("LANE_CHANGE", LateralTask::kLaneChange)
      .value("AVOID", LateralTask::kAvoid);
  py::enum_<LongitudinalTask>(m, "LongitudinalTask")
      .value("CONSTANT_SPEED", LongitudinalTask::kConstantSpeed)
      .value("ADAPTIVE_CRUISE", LongitudinalTask::kAdaptiveCruise)
      .value("STOP", LongitudinalTask::kStop);

  py::class_<EgoObservation> ego(m, "EgoObservation", "Measured ego state, Frenet frame (SI units).");
  keyword_init(ego)
      .def_readwrite("s", &EgoObservation::s)
      .def_readwrite("d", &EgoObservation::d, "lateral offset, positive to the left")
      .def_readwrite("heading", &EgoObservation::heading, "relative to the reference line")
      .def_readwrite("v", &EgoObservation::v)
      .def_readwrite("a", &EgoObservation::a)
      .def_readwrite("delta", &EgoObservation::delta, "front steering angle")
      .def_readwrite("vy", &EgoObservation::vy)
      .def_readwrite("yaw_rate", &EgoObservation::yaw_rate);

  py::class_<AgentObservation> agent(m, "AgentObservation", "An observed road user (Frenet centre and velocity).");
  keyword_init(agent)
      .def_readwrite("id", &AgentObservation::id)
      .def_readwrite("kind", &AgentObservation::kind)
      .def_readwrite("s", &AgentObservation::s)
      .def_readwrite("d", &AgentObservation::d)
      .def_readwrite("vs", &AgentObservation::vs)
      .def_readwrite("vd", &AgentObservation::vd)
      .def_readwrite("acceleration", &AgentObservation::acceleration)
      .def_readwrite("heading", &AgentObservation::heading)
      .def_readwrite("length", &AgentObservation::length)
      .def_readwrite("width", &AgentObservation::width);

  py::class_<CurvatureProfile> curvature(m, "CurvatureProfile",
                                         "kappa = kappa[i] on [s_start[i], s_start[i+1]); empty: straight.");
  keyword_init(curvature)
      .def_readwrite("s_start", &CurvatureProfile::s_start)
      .def_readwrite("kappa", &CurvatureProfile::kappa);

  py::class_<ConflictZone::Occupancy> occupancy(m, "Occupancy", "When an agent occupies a conflict zone [s from now].");
  keyword_init(occupancy)
      .def_readwrite("agent_id", &ConflictZone::Occupancy::agent_id)
      .def_readwrite("t_from", &ConflictZone::Occupancy::t_from)
      .def_readwrite("t_to", &ConflictZone::Occupancy::t_to);
  py::class_<ConflictZone> conflict(m, "ConflictZone", "A stretch the ego must not stand in while others need it.");
  keyword_init(conflict)
      .def_readwrite("s_enter", &ConflictZone::s_enter)
      .def_readwrite("s_exit", &ConflictZone::s_exit)
      .def_readwrite("occupancy", &ConflictZone::occupancy);

  py::class_<RoadZone> zone(m, "RoadZone", "A stretch of road with a rule for user primitives (kind 'speed_limit', ...).");
  keyword_init(zone)
      .def_readwrite("kind", &RoadZone::kind)
      .def_readwrite("id", &RoadZone::id)
      .def_readwrite("s_begin", &RoadZone::s_begin)
      .def_readwrite("s_end", &RoadZone::s_end)
      .def_readwrite("d_right", &RoadZone::d_right)
      .def_readwrite("d_left", &RoadZone::d_left)
      .def_readwrite("value", &RoadZone::value);

  py::class_<Observation> observation(m, "Observation", R"doc(
One cycle's observation (builder/observation.hpp): time, ego, agents, curvature of the reference
line, road bounds d_min/d_max, conflict zones and road zones. MpcBuilder.step validates it
(ValueError naming the field).)doc");
  keyword_init(observation)
      .def_readwrite("time", &Observation::time)
      .def_readwrite("ego", &Observation::ego)
      .def_readwrite("agents", &Observation::agents, "a list (copied in and out)")
      .def_readwrite("curvature", &Observation::curvature)
      .def_readwrite("d_min", &Observation::d_min)
      .def_readwrite("d_max", &Observation::d_max)
      .def_readwrite("conflict_zones", &Observation::conflict_zones)
      .def_readwrite("zones", &Observation::zones)
      .def_readwrite("road_friction", &Observation::road_friction,
                     "tyre-road friction under the ego; 0: unknown (the configured acceleration limits alone)")
      .def("validate", [](const Observation& o) { validate(o); }, "Raises ValueError naming a bad field.");

  py::class_<TaskCommand> task(m, "TaskCommand", R"doc(
The behaviour layer's command (builder/task_command.hpp): a lateral task (LANE_KEEP / LANE_CHANGE
to d_ref, AVOID obstacle avoid_id, passing in the lane at pass_d, NaN: the builder's choice) and a
longitudinal one (CONSTANT_SPEED v_ref,
ADAPTIVE_CRUISE behind lead_id at gap, STOP at s_stop).)doc");
  keyword_init(task)
      .def_readwrite("lateral", &TaskCommand::lateral)
      .def_readwrite("d_ref", &TaskCommand::d_ref)
      .def_readwrite("avoid_id", &TaskCommand::avoid_id)
      .def_readwrite("pass_d", &TaskCommand::pass_d)
      .def_readwrite("longitudinal", &TaskCommand::longitudinal)
      .def_readwrite("v_ref", &TaskCommand::v_ref)
      .def_readwrite("lead_id", &TaskCommand::lead_id)
      .def_readwrite("gap", &TaskCommand::gap)
      .def_readwrite("s_stop", &TaskCommand::s_stop);
}

}  // namespace mpcb::python

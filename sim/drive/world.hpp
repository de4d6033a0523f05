#pragma once
/// The state of one drive: the map, the ego plant's state, the agents (whose motion is a function
/// of time) and the time. Produced by the spawner, advanced by the drive runner, read by the task
/// scripts, the observation builder and the end conditions.

#include <memory>
#include <vector>

#include "sim/agents/agents.hpp"
#include "sim/drive/plant.hpp"
#include "sim/road/scenario_road.hpp"

namespace mpcb::sim {

struct World {
  std::shared_ptr<const ScenarioRoad> road;
  VehicleParams ego_params;
  PlantState ego;
  std::vector<Agent> agents;
  double time = 0.0;

  OrientedBox ego_footprint() const {
    return {Vec2(ego.x, ego.y), ego.yaw, ego_params.length, ego_params.width};
  }
  /// Arc length of the ego's centre on its reference path.
  double ego_s() const { return road->ego_path->project(Vec2(ego.x, ego.y)).s; }
};

}  // namespace mpcb::sim

#pragma once
/// A world of a scenario's map with the ego at (x, y, yaw, v) and no agents, for the tests of the
/// task scripts and the end conditions.

#include <memory>

#include "sim/road/scenario_road.hpp"
#include "sim/drive/world.hpp"

namespace mpcb::sim::testing {

inline World world_of(const Scenario& sc, double x, double y, double yaw = 0.0, double v = 10.0) {
  World w;
  w.road = std::make_shared<const ScenarioRoad>(build_road(sc));
  w.ego_params = sc.ego_vehicle;
  w.ego = PlantState{x, y, yaw, v};
  return w;
}

}  // namespace mpcb::sim::testing

#pragma once
/// The obstacles of a CommonRoad file as the simulator's agents: each dynamic obstacle replays
/// its recorded states (sim::RecordedMotion: present only from its first to its last recorded
/// step), each static obstacle stands. Kind by type: pedestrian → pedestrian (a circle around
/// the shape), every other dynamic type → vehicle, static obstacles → obstacle. The footprint is
/// the shape's bounding rectangle in the obstacle's frame (CommonRoad's judge uses the exact
/// shape: commonroad/judge.hpp). The controller sees the agents through the observation, i.e.
/// their current state only.

#include <set>
#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "sim/agents/agents.hpp"

namespace mpcb::commonroad {

std::vector<sim::Agent> make_agents(const Scenario& scenario, const std::set<int>& excluded = {});

/// Length and width of the shape's bounding rectangle in its own frame.
std::pair<double, double> shape_extent(const Shape& shape);

}  // namespace mpcb::commonroad

#pragma once
/// Spawning the initial world of a drive from a scenario and a seed, bit for bit reproducibly
/// (sim/scenario/random.hpp). The draws follow docs/scenarios.md, "Spawn order of the random draws";
/// each agent is drawn again (up to spawn.max_attempts times) until it satisfies the spawn
/// sanity rules against the ego and every agent placed before it:
///  - its footprint overlaps neither the ego's nor another agent's at t = 0;
///  - a vehicle is at least spawn.min_vehicle_gap (10 m) bumper to bumper from every other vehicle
///    of its own lane (the ego included);
///  - TI: crossing vehicles arrive at the junction at least crossing_separation (2.5 s) apart.
/// Nothing else is filtered. When an agent cannot be placed, SpawnError names the scenario, the
/// seed and the agent.

#include <cstdint>
#include <stdexcept>

#include "sim/drive/world.hpp"

namespace mpcb::sim {

class SpawnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The world of drive `seed` at t = 0. `road` may be shared between drives of one scenario.
World spawn(const Scenario& scenario, std::uint64_t seed,
            std::shared_ptr<const ScenarioRoad> road = nullptr);

}  // namespace mpcb::sim

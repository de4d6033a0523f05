#pragma once
/// Conflict areas of the map (the lane the ego's turn crosses, a crosswalk) and what perception
/// reports about them each cycle (builder::ConflictZone): where along the ego path its footprint
/// overlaps the area, and when other road users are predicted to occupy the part the ego sweeps.

#include <string>
#include <vector>

#include "builder/observation.hpp"
#include "sim/road/geometry.hpp"
#include "sim/road/reference_path.hpp"

namespace mpcb::sim {

struct World;

struct ConflictArea {
  std::string name;
  OrientedBox area;
  /// Ego centre positions on its path between which the footprint (posed on the path) overlaps
  /// the area; s_enter > s_exit when the path never comes near it.
  double s_enter = 0.0, s_exit = -1.0;
  /// The ego footprints posed on the path across [s_enter, s_exit], every 0.5 m: what the ego
  /// sweeps there.
  std::vector<OrientedBox> swept;
};

/// Sweeps the ego footprint (length × width, centred on the path) along `path` to find the span.
ConflictArea make_conflict_area(std::string name, const OrientedBox& area, const ReferencePath& path,
                                double ego_length, double ego_width);

struct OccupancyPrediction {
  double radius = 80.0;   ///< [m] agents within this of the ego centre (the observation's)
  double horizon = 10.0;  ///< [s]
  double step = 0.1;      ///< [s]
  double margin = 0.5;    ///< [m] footprints grown by this
};

/// The zone of every area the ego has not left, each agent's occupancy predicted at constant
/// velocity from its current state (not from its scripted future: a standing pedestrian is
/// predicted to stand). An agent inside at the horizon is reported until the horizon.
std::vector<builder::ConflictZone> predict_conflict_zones(const std::vector<ConflictArea>& areas,
                                                          const World& world,
                                                          const OccupancyPrediction& prediction);

}  // namespace mpcb::sim

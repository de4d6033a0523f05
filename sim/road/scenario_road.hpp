#pragma once
/// The map of a scenario as lanelets, and what the rest of the simulator reads off it: the ego's
/// reference path (the route through the lanelets), the lane paths other vehicles follow, the
/// drivable area, and the marks the task scripts and end conditions refer to.
///
/// Layouts (world frame X east, Y north; left-hand traffic):
///  - AL, OA: a straight road along +X from X = 0 to the road length, lanes numbered from the
///    left (north): lane i has its centre at Y = ((n − 1)/2 − i)·w. Lanelet id = lane index.
///  - SD: one lanelet (id 0) of the road's width, centre line Y = 0, X from 0 to the length.
///  - TI: two 2-lane roads crossing at the origin, junction box |X|, |Y| ≤ J/2. Lanelets:
///    1 south arm northbound (X ∈ [−w, 0]), 2 south arm southbound, 3 north arm southbound
///    (X ∈ [0, w]), 4 north arm northbound, 5 east arm eastbound (Y ∈ [0, w]), 6 east arm
///    westbound, 7 west arm eastbound, 8 west arm westbound; in the box: 10 the right turn
///    1 → 10 → 5 (an arc of the turn radius, tangent to both lane centres, with straight pieces
///    in the box if the radius is below J/2 + w/2), 11 straight southbound 3 → 11 → 2.
///    The ego's route is 1 → 10 → 5; crossing vehicles follow 3 → 11 → 2.

#include <memory>
#include <utility>
#include <vector>

#include "sim/road/conflict_zone.hpp"
#include "sim/road/drivable_area.hpp"
#include "sim/road/lanelet.hpp"
#include "sim/road/reference_path.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

struct ScenarioRoad {
  LaneletMap map;
  DrivableArea drivable;
  std::shared_ptr<const ReferencePath> ego_path;
  std::vector<int> ego_chain;       ///< lanelets along the ego path
  std::vector<double> ego_chain_s;  ///< arc length on ego_path where each of them starts
  /// AL, OA: the centre line of lane i; TI: [0] the crossing vehicles' southbound path; SD: the road's.
  std::vector<std::shared_ptr<const ReferencePath>> lane_paths;
  /// AL, OA: d of lane i's centre on the ego path (lane 0 leftmost: largest d).
  std::vector<double> lane_offsets;
  double junction_entry_s = 0.0;  ///< TI: ego path enters the junction box
  double junction_exit_s = 0.0;   ///< TI: ego path leaves it (start of the exit arm)
  double stop_line_s = 0.0;       ///< SD: the stop line on the ego path
  /// TI: the crossed lane inside the junction box and the exit arm's crosswalk.
  std::vector<ConflictArea> conflict_areas;

  /// Lateral bounds (d_min, d_max) of the road surface around the ego path at arc length s
  /// (all lanes of the carriageway, both directions; in the junction the turn lanelet only).
  std::pair<double, double> lateral_bounds(double s) const;
};

/// Builds the map of `scenario`. Throws std::invalid_argument if its geometry is inconsistent.
ScenarioRoad build_road(const Scenario& scenario);

}  // namespace mpcb::sim

#pragma once
/// A drive log as the replay the report shows (docs/results-format.md, "drives/<SC>_<seed>.json"):
/// the map (lanes, drivable surfaces, crosswalk, stop line, reference path), the footprints, and
/// frames at a decimated rate with the predicted trajectories in world coordinates.

#include <nlohmann/json_fwd.hpp>

#include "sim/drive/drive_log.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

/// `frame_period` is the time between frames [s]; it is rounded to whole control periods.
nlohmann::json replay_json(const DriveLog& log, const Scenario& scenario, double frame_period = 0.1);

}  // namespace mpcb::sim

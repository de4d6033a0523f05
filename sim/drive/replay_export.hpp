#pragma once
/// A drive log as the replay the report shows (docs/results-format.md, "drives/<SC>_<seed>.json"):
/// the map (lanes, drivable surfaces, crosswalk, stop line, reference path), the footprints, and
/// frames at a decimated rate with the predicted trajectories in world coordinates.

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>

#include "sim/drive/drive_log.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

/// `frame_period` is the time between frames [s]; it is rounded to whole control periods.
nlohmann::json replay_json(const DriveLog& log, const Scenario& scenario, double frame_period = 0.1);

/// What a replay of another source (CommonRoad) adds to the frames.
struct ReplayFrameOptions {
  /// Whether agent k of log.agents is on the map at time t (empty: always).
  std::function<bool(std::size_t k, double t)> present;
  /// Fields of its own added to the frame of a cycle.
  std::function<void(const CycleRecord& cycle, nlohmann::json& frame)> extra;
};
/// Control periods between frames: `frame_period` rounded, at least one.
int frame_stride(const DriveLog& log, double frame_period);
/// The frames of a replay: ego, agents, latest prediction, the controller's diagnostics.
nlohmann::json replay_frames(const DriveLog& log, double frame_period, const ReplayFrameOptions& options = {});
/// A polyline as [[x, y], …] in millimetres.
nlohmann::json replay_points(const Polyline& line);

}  // namespace mpcb::sim

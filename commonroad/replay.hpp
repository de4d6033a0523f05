#pragma once
/// A CommonRoad drive as the replay `mpcb report` shows (docs/results-format.md,
/// "drives/<SC>_<seed>.json"): the lanelet network as lanes (left, right, centre), the stop
/// lines, the reference path, the recorded obstacles in the frames they are present in, the ego
/// and its predictions; and the verdict of the drive as JSON for commonroad.json.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "commonroad/cr_drive.hpp"

namespace mpcb::commonroad {

nlohmann::json replay_json(const Scenario& scenario, const DriveOutcome& drive, const std::string& name, std::int64_t seed,
                           const std::set<int>& excluded, double frame_period = 0.1);

/// The verdict, the end, the 1 ms checks, compliance and timing of one drive.
nlohmann::json outcome_json(const DriveOutcome& drive);

}  // namespace mpcb::commonroad

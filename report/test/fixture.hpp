#pragma once
/// Fixture results for the report: a results DIR in the documented format (docs/results-format.md)
/// with plausible drives of the four scenarios (AL, OA, TI, SD of docs/scenarios.md).
///
/// This is *not* the simulator: the ego follows a scripted speed and lateral-offset law along its
/// reference path (yielding, following, lane change, avoidance, stopping), the agents move at
/// constant velocity, the "predicted" trajectories are the ego's scripted future and the agents'
/// constant-velocity extrapolation, and the primitive sets, state dimensions, residuals and
/// timings are made up from the scene by the paper's rules. Collisions are checked on the
/// footprints, so an outcome is what the picture shows. Some seeds are made to fail on purpose
/// (a lane change into an occupied gap, a pedestrian who stops on the crosswalk, one who steps out
/// in front of the car), so the report has failures to show.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mpcb::report::fixture {

struct FixtureOptions {
  int drives_per_scenario = 6;  ///< seeds base_seed … base_seed + n − 1
  long long base_seed = 0;
  std::vector<std::string> scenarios = {"AL", "OA", "TI", "SD"};
};

/// One replay log of `scenario` ("AL", "OA", "TI" or "SD") for `seed`.
nlohmann::json make_drive(const std::string& scenario, long long seed);

/// Writes DIR/summary.json and DIR/drives/<SC>_<seed>.json for every drive.
void write_fixture_results(const std::filesystem::path& dir, const FixtureOptions& options = {});

}  // namespace mpcb::report::fixture

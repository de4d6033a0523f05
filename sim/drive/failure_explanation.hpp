#pragma once
/// A failed drive in the words a driving engineer uses, from its log: who hit whom and how
/// (from behind while standing, a pedestrian from the right, …), at what speed, and what the
/// controller was doing in the last second (a lane change, braking on the minimal-risk fallback,
/// a plan that had diverged). Shown beside the reason in summary.json and the report.

#include <string>

#include "sim/drive/drive_runner.hpp"

namespace mpcb::sim {

/// "" for a successful drive or one without a log.
std::string explain_failure(const DriveResult& result);

}  // namespace mpcb::sim

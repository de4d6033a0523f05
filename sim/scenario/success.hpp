#pragma once
/// End conditions and success rules of docs/scenarios.md as functions of the world state.
///
/// A drive fails, and ends at once, when the ego's footprint overlaps an agent's
/// ("collision:<kind>/<id>", the first in agent order) or leaves the drivable area ("off_road");
/// the drive runner adds "solver_failure" (controller failure, NaN/Inf). It succeeds when the
/// scenario's task is completed before its time limit, otherwise it ends at the limit with
/// "timeout". Task completion:
///  - AL: at t = end.time: |d − d_lane1| < lateral_tolerance and |heading error| < heading_tolerance
///    (checked only at the end; the time limit is that end time);
///  - OA: the front bumper passes beyond_last_obstacle past the centre of the farthest obstacle;
///  - TI: the rear bumper is exit_distance into the exit arm (along the route);
///  - SD: |v| < standstill_speed for standstill_time, with the front bumper within stop_window
///    before the stop line and not beyond it.
/// Bumpers are taken along the ego's reference path: s ± length/2 of the centre.

#include <optional>
#include <string>

#include "sim/drive/world.hpp"

namespace mpcb::sim {

/// Index into world.agents of the first agent the ego overlaps now, if any.
std::optional<std::size_t> first_collision(const World& world);
/// Whether the ego's footprint is not entirely inside the drivable area.
bool off_road(const World& world);
/// Whether the task is complete in this state; `standstill` is how long the ego has been below
/// the standstill speed (SD only).
bool task_completed(const Scenario& scenario, const World& world, double standstill = 0.0);

/// What completing the task asks of the ego at the time limit, as bounds a plan's last state can
/// be held to (sim/hindsight: could a timed-out drive have completed its task in time?): the
/// centre's arc length `s` and lateral offset `d` on the ego path, the heading error, and a
/// standstill below `still_speed` over the last `still_time`. `what` says it in words.
struct TaskGoal {
  double s_min = -1e9, s_max = 1e9;
  double d_min = -1e9, d_max = 1e9;
  double heading_max = 1e9;  ///< [rad] |heading − path heading|
  double still_time = 0.0;   ///< [s]
  double still_speed = 0.0;  ///< [m/s]
  std::string what;
};
/// The goal of `scenario`'s task in `world` (its road and agents; OA's obstacles stand still).
TaskGoal task_goal(const Scenario& scenario, const World& world);

struct Outcome {
  bool ended = false;
  bool success = false;
  std::string reason;  ///< "" on success
  int agent_id = -1;   ///< the agent of a collision
};

/// Checks the end conditions along a drive (it keeps the standstill timer of SD).
class EndMonitor {
 public:
  explicit EndMonitor(const Scenario& scenario) : scenario_(scenario) {}
  /// Call after every plant step; `dt` is the time since the previous call.
  Outcome check(const World& world, double dt);
  double standstill() const { return standstill_; }

 private:
  const Scenario& scenario_;
  double standstill_ = 0.0;
};

}  // namespace mpcb::sim

#pragma once
/// Gap acceptance at conflict zones (an extension of the paper's Aggregator rules).
///
/// The MPC sees 3 s ahead; crossing a junction and the crosswalk behind it takes the ego longer
/// from a standstill, and the space between them is shorter than the ego. An MPC left to find the
/// timing alone creeps into the crossed lane and is caught there. So, before the ego reaches a
/// conflict zone (builder/observation.hpp), the builder checks the gap: from the ego's state at
/// the reference speed it predicts when the ego would enter and leave each zone and compares that
/// with the zones' predicted occupancy, with a safety time on each side. Zones with no room for
/// the ego to stand between them are one: it enters the first only when it can pass them all.
/// When the gap is not acceptable and the ego can still stop comfortably before the first zone,
/// the longitudinal task becomes Stop at the zone's entry (the MPC still plans the motion, with
/// the crossing agents' safety primitives); once the gap opens, the task as commanded.

#include <vector>

#include "builder/observation.hpp"
#include "builder/task_command.hpp"

namespace mpcb::builder {

struct GapAcceptanceSettings {
  bool enabled = true;
  double go_acceleration = 1.0;    ///< [m/s²] assumed acceleration towards v_ref when going
  double time_before = 1.0;        ///< [s] a zone must be free this long before the ego enters
  double time_after = 1.5;         ///< [s] and this long after it has left
  /// While yielding, the gap must be free for (1 + release_extra) × the safety times before the
  /// ego goes: a gap at the margin does not toggle Stop and the commanded task every cycle.
  double release_extra = 0.3;
  double max_deceleration = 3.0;   ///< [m/s²] yield only if the ego can stop at this or less
  double stop_margin = 0.5;        ///< [m] the ego centre waits this far before s_enter
  double join_gap = 1.0;           ///< [m] zones closer than this along the line form one

  /// Throws std::invalid_argument naming the setting when a value is out of range.
  void validate() const;
};

class GapAcceptance {
 public:
  /// `cg_to_front`: ego centre to front bumper [m] (the Stop primitive's line is the bumper's).
  GapAcceptance(GapAcceptanceSettings settings, double cg_to_front);

  /// The task to compose this cycle: `task`, or Stop before the next conflict zone.
  const TaskCommand& apply(const Observation& observation, const TaskCommand& task);

  bool yielding() const { return yielding_; }
  void reset() { yielding_ = false; }

 private:
  /// Seconds for the ego to cover `distance` from speed v0 towards v_ref at go_acceleration.
  double time_to_cover(double distance, double v0, double v_ref) const;

  GapAcceptanceSettings settings_;
  double cg_to_front_;
  bool yielding_ = false;
  TaskCommand effective_;
  std::vector<std::size_t> order_;  // zones by s_enter, reused
};

}  // namespace mpcb::builder

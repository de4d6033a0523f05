#pragma once
/// The behaviour layer: per scenario, the task-command script of docs/scenarios.md, producing the
/// builder::TaskCommand of each control cycle from the world state. Lateral offsets (d_ref) and
/// arc lengths (s_stop) are in the Frenet frame of the ego's reference path.
///  - AL: t < switch_time: lane keep lane 0 + ACC on the nearest vehicle ahead in the ego's lane
///    (gap d_acc, v_ref the set speed; CS at the set speed if no vehicle is ahead within the
///    observation radius); from then on lane change to the target lane + CS.
///  - OA: lane keep on the nearest lane centre + CS; when an obstacle in the ego's lane (its
///    centre within half a lane of the nearest lane centre) has its near face less than
///    avoid_trigger ahead of the front bumper: avoid it (d_ref stays that lane's centre) + CS,
///    until its far face is avoid_release behind the rear bumper.
///  - TI: lane keep on the route + CS at speed_near while the footprint is within near_distance
///    of the junction box along the route (front bumper ≥ entry − near_distance and rear bumper
///    ≤ exit + near_distance), speed_far elsewhere.
///  - SD: lane keep on the centre line + CS; once the stop line is less than stop_trigger ahead of
///    the front bumper: lane keep + stop at the stop line (latched).

#include <memory>

#include "builder/task_command.hpp"
#include "sim/drive/world.hpp"

namespace mpcb::sim {

class TaskScript {
 public:
  virtual ~TaskScript() = default;
  /// The command for the current cycle. May keep state between calls (OA, SD).
  virtual builder::TaskCommand command(const World& world) = 0;
};

std::unique_ptr<TaskScript> make_task_script(const Scenario& scenario);

}  // namespace mpcb::sim

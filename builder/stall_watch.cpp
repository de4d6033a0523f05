#include "builder/stall_watch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpcb::builder {

void StallWatchSettings::validate() const {
  const auto fail = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument("[mpcb::builder::StallWatchSettings] " + field + " " + what);
  };
  if (!(speed > 0.0) || !std::isfinite(speed)) fail("speed", "must be a finite number > 0");
  if (!(time > 0.0) || !std::isfinite(time)) fail("time", "must be a finite number > 0");
  if (newton_iterations < 1) fail("newton_iterations", "must be at least 1");
}

StallWatch::StallWatch(StallWatchSettings settings) : settings_(settings) { settings_.validate(); }

bool StallWatch::due(double time, double ego_speed, const TaskCommand& task) {
  const bool against_task = task.longitudinal == LongitudinalTask::kConstantSpeed &&
                            task.v_ref > settings_.speed && std::abs(ego_speed) < settings_.speed;
  if (!settings_.enabled || !against_task) {
    standing_ = false;
    return false;
  }
  if (!standing_) {
    standing_ = true;
    since_ = time;
    return false;
  }
  // A small tolerance: the control period's multiples are not exact in floating point.
  if (time - since_ < settings_.time - 1e-9) return false;
  since_ = time;
  return true;
}

}  // namespace mpcb::builder

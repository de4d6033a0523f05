#pragma once
/// The Aggregator (paper, "Aggregator"): selects the primitive set of this cycle by simple rules.
///  - the task command picks the lateral (LK, LC, Avoid) and longitudinal (CS, ACC, Stop) primitive;
///  - the measured speed picks the ego model: KBM at ≤ 5.0 m/s, DBM above (with a hysteresis band
///    so that the model does not chatter around the threshold);
///  - one safety primitive per considered agent (PED for pedestrians; PV for vehicles travelling
///    along the reference line in the ego's direction and for obstacles that are not the one being
///    avoided; CV for every other vehicle: crossing or oncoming, as at the intersection),
///    nearest first, within a distance, capped per kind. A vehicle the task refers to (ACC's lead)
///    is always considered;
///  - LC keeps d_safe^lc to the nearest vehicle in the target lane until the ego has merged
///    (|d − d_ref| ≤ lc_merged_offset, latched until the lateral task changes); afterwards to the
///    nearest vehicle ahead in that lane only: a vehicle behind is a PV like any other.

#include "builder/observation.hpp"
#include "builder/primitive_set.hpp"
#include "builder/task_command.hpp"

namespace mpcb::builder {

struct AggregatorSettings {
  double kbm_max_speed = 5.0;  ///< [m/s] KBM at or below, DBM above (paper)
  double hysteresis = 0.25;    ///< [m/s] half-width of the switching band around kbm_max_speed
  double consider_distance = 60.0;  ///< [m] agents farther from the ego are left out
  int max_parallel = 8;        ///< PV cap
  int max_crossing = 3;        ///< CV cap
  int max_pedestrians = 3;     ///< PED cap
  /// A vehicle is a crossing vehicle when its heading relative to the reference line is farther
  /// than this from 0 [rad] (crossing, turning across or oncoming).
  double crossing_heading = 0.6;
  /// [m] the lane change has merged once the ego centre is this close to the target lane's
  /// centre: from then on LC's distance row keeps to the nearest vehicle *ahead* in the lane. On
  /// the nearest either way the row squeezed the ego between the vehicles ahead and behind.
  double lc_merged_offset = 1.0;

  /// Throws std::invalid_argument naming the setting when a value is out of range.
  void validate() const;
};

class Aggregator {
 public:
  explicit Aggregator(AggregatorSettings settings = {});

  /// Fills `out` (its storage is reused across cycles). Throws std::invalid_argument when the
  /// task names an agent that is not observed or a task parameter is not finite.
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& out);

  const AggregatorSettings& settings() const { return settings_; }
  /// Forget the ego-model state (the hysteresis), as at the start of a new drive.
  void reset() {
    kinematic_ = true;
    merged_ = false;
  }

 private:
  AggregatorSettings settings_;
  bool kinematic_ = true;  // current ego model, for the hysteresis
  bool merged_ = false;    // the current lane change has reached its target lane
  double merged_d_ref_ = 0.0;
  std::vector<std::pair<double, int>> candidates_;  // (distance, agent index), reused
};

/// Checks that every number of an observation is finite and agent ids are unique; throws
/// std::invalid_argument naming the field otherwise.
void validate(const Observation& observation);

}  // namespace mpcb::builder

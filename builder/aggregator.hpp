#pragma once
/// The Aggregator (paper, "Aggregator"): selects the primitive set of this cycle by rules. It
/// runs the registered selection rules (builder/selection_rule.hpp) in order, then orders the
/// requests by their type's role — ego model, lateral, longitudinal, safety, user — so
/// that sets of the same shape share one signature. The driving library's rules
/// (builder/driving/) are:
///  - ego model: the measured speed picks KBM at ≤ kbm_max_speed, DBM above, with a hysteresis
///    band so that the model does not chatter around the threshold;
///  - agents: one safety primitive per considered agent (PED for pedestrians; PV for vehicles
///    travelling along the reference line in the ego's direction and for obstacles that are not
///    the one being avoided; CV for every other vehicle: crossing or oncoming, as at the
///    intersection), nearest first, within a distance, capped per kind. A vehicle the task
///    refers to (ACC's lead) is always considered;
///  - lateral and longitudinal task: the task command picks LK, LC or Avoid, and CS, ACC or Stop.
///    LC keeps d_safe^lc to the nearest vehicle in the target lane until the ego has merged
///    (|d − d_ref| ≤ lc_merged_offset, latched until the lateral task changes); afterwards to the
///    nearest vehicle ahead in that lane only: a vehicle behind is a PV like any other.

#include <memory>
#include <vector>

#include "builder/observation.hpp"
#include "builder/primitive_pool.hpp"
#include "builder/primitive_set.hpp"
#include "builder/selection_rule.hpp"
#include "builder/task_command.hpp"

namespace mpcb::builder {

/// Settings of the driving library's selection rules.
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
  /// Rules name types of `pool` (which must outlive the Aggregator).
  explicit Aggregator(const PrimitivePool& pool);
  Aggregator(const Aggregator&) = delete;
  Aggregator& operator=(const Aggregator&) = delete;

  /// Appends a rule: it runs after those added before it.
  void add_rule(std::unique_ptr<SelectionRule> rule);
  std::vector<std::string> rule_names() const;

  /// Fills `out` (its storage is reused across cycles). Throws std::invalid_argument when a task
  /// parameter is not finite, a rule cannot serve the task, or a rule asks for a type the pool
  /// does not have.
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& out);

  /// Forget what the rules keep across cycles (the ego model's hysteresis, a lane change's
  /// merge), as at the start of a new drive.
  void reset();

 private:
  const PrimitivePool& pool_;
  std::vector<std::unique_ptr<SelectionRule>> rules_;
};


}  // namespace mpcb::builder

#pragma once
/// The symbolic task command of the behaviour layer, with its parameters (paper: "lane change",
/// "stop 100 m ahead", …). The Aggregator maps it to one lateral and one longitudinal primitive.

#include <limits>

namespace mpcb::builder {

enum class LateralTask { kLaneKeep, kLaneChange, kAvoid };
enum class LongitudinalTask { kConstantSpeed, kAdaptiveCruise, kStop };

struct TaskCommand {
  LateralTask lateral = LateralTask::kLaneKeep;
  double d_ref = 0.0;         ///< lane keep / lane change: lateral offset of the target lane centre
  int avoid_id = -1;          ///< avoid: id of the obstacle (an AgentObservation of kind obstacle)
  /// avoid: the lateral offset of the lane centre the ego passes the obstacle in; NaN: no side
  /// given (gap acceptance chooses one where it can; without, Avoid has no lateral reference, as
  /// in Table I).
  double pass_d = std::numeric_limits<double>::quiet_NaN();

  LongitudinalTask longitudinal = LongitudinalTask::kConstantSpeed;
  double v_ref = 0.0;         ///< constant speed: reference speed [m/s]
  int lead_id = -1;           ///< adaptive cruise: id of the lead vehicle
  double gap = 20.0;          ///< adaptive cruise: target distance d_acc [m]
  double s_stop = 0.0;        ///< stop: arc length of the stop line [m]
};

}  // namespace mpcb::builder

#pragma once
/// The symbolic task command of the behaviour layer, with its parameters (paper: "lane change",
/// "stop 100 m ahead", …). The Aggregator maps it to one lateral and one longitudinal primitive.

namespace mpcb::builder {

enum class LateralTask { kLaneKeep, kLaneChange, kAvoid };
enum class LongitudinalTask { kConstantSpeed, kAdaptiveCruise, kStop };

struct TaskCommand {
  LateralTask lateral = LateralTask::kLaneKeep;
  double d_ref = 0.0;         ///< lane keep / lane change: lateral offset of the target lane centre
  int avoid_id = -1;          ///< avoid: id of the obstacle (an AgentObservation of kind obstacle)

  LongitudinalTask longitudinal = LongitudinalTask::kConstantSpeed;
  double v_ref = 0.0;         ///< constant speed: reference speed [m/s]
  int lead_id = -1;           ///< adaptive cruise: id of the lead vehicle
  double gap = 20.0;          ///< adaptive cruise: target distance d_acc [m]
  double s_stop = 0.0;        ///< stop: arc length of the stop line [m]
};

}  // namespace mpcb::builder

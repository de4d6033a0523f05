#pragma once
/// When the builder discards a plan that keeps the ego standing against its task (docs/builder.md,
/// "Standing against the task").
///
/// The continuation tracks a stationary point of the problem; at v = 0 the steering moves
/// nothing, and a plan that stands with the wheels turned towards an obstacle's barrier is one
/// (OA: the ego beside the obstacle, its corners on the road edge, for 30 s, while a cold start
/// from the same state drives off at once). A constant-speed task never asks the ego to stand:
/// standing `time` seconds under one, the builder discards the plan and lets Newton-GMRES start
/// from zero inputs within the cycle's budget, again every `time` seconds it still stands. Where
/// something does hold the ego (a pedestrian in its path, a car stopped ahead), the new plan
/// stands too; the plan check judges it as every other.

#include "builder/task_command.hpp"

namespace mpcb::builder {

struct StallWatchSettings {
  bool enabled = true;
  double speed = 0.1;  ///< [m/s] below this the ego stands
  double time = 2.0;   ///< [s] standing this long under a constant-speed task discards the plan
  int newton_iterations = 5;  ///< scheduled from zero inputs (within the evaluation budget)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

class StallWatch {
 public:
  explicit StallWatch(StallWatchSettings settings);
  /// Called every cycle before the solver's update: whether to discard the plan now.
  bool due(double time, double ego_speed, const TaskCommand& task);
  void reset() { standing_ = false; }

 private:
  StallWatchSettings settings_;
  bool standing_ = false;
  double since_ = 0.0;  ///< when the ego began to stand, or the last discard
};

}  // namespace mpcb::builder

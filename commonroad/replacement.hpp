#pragma once
/// More drives from the same recordings (issue 13, item 4): every dynamic vehicle recorded for
/// at least `min_steps` becomes a planning problem. It is removed from the traffic and the ego
/// starts in its place (its first recorded state, yaw rate and slip angle 0); the goal is a
/// rectangle around its last recorded position (along its last heading, `goal_length` ×
/// `goal_width`), reached within its last recorded step ± `time_tolerance` steps. The rest of
/// the traffic replays as recorded, so it cannot react to the ego: a follower that drove into
/// the replaced vehicle's place behind it may drive into the ego. classify_collision tells such
/// rear-end collisions apart.

#include <string>
#include <vector>

#include "commonroad/cr_scenario.hpp"
#include "commonroad/ks_feasibility.hpp"

namespace mpcb::commonroad {

struct ReplacementSettings {
  int min_steps = 20;          ///< recorded steps needed [steps]
  double min_travel = 5.0;     ///< [m] a vehicle that hardly moves is no driving task
  double goal_length = 10.0;   ///< [m] along the last heading (at least the vehicle's length + 4 m)
  double goal_width = 2.0;     ///< [m]
  int time_tolerance = 10;     ///< [steps]
  double braking_margin = 0.5; ///< [m/s²] see classify_collision
};

struct ReplacementProblem {
  int obstacle_id = 0;
  PlanningProblem problem;
};

std::vector<ReplacementProblem> replacement_problems(const Scenario& scenario, const ReplacementSettings& settings = {});

/// For a collision of the ego with obstacle `other_id` at step k: "rear_end_unreactive" when the
/// other road user hit the ego from behind (its centre behind the ego's rear half, in the ego's
/// frame) while the ego was not braking harder than the replaced vehicle braked at that step (by
/// more than braking_margin): a recorded follower that cannot react. "ego_at_fault" otherwise.
std::string classify_collision(const Scenario& scenario, int replaced_id, int other_id, const std::vector<KsState>& trajectory,
                               int step, const ReplacementSettings& settings = {});

}  // namespace mpcb::commonroad

#pragma once
/// Whether a failed drive was avoidable: from the ego's logged state a few seconds before the
/// failure, search offline for a plan that stays on the road and clear of every agent, knowing
/// what the agents actually did (they are non-reactive, so hindsight is exact).
///
/// The search is an NLP solved by IPOPT with *hard* constraints, independent of the MPC's
/// formulation:
///   ego model  the kinematic single track about the centre of gravity, state
///              (X, Y, ψ, v, δ, a), inputs (δ̇, ȧ), RK4 between nodes `step` apart, the plant's
///              limits on δ, δ̇, a (cut to ±μg), ȧ, v ≥ 0 and the friction circle
///              a² + (v² tan δ / L)² ≤ (μg)²;
///   road       the four footprint corners inside the road's lateral bounds around the ego path
///              (ScenarioRoad::lateral_bounds) with `margin`;
///   agents     three covering circles of the ego against the agents' covering circles (three
///              per vehicle, one per pedestrian or obstacle) at their true positions, `margin`
///              apart, at every node;
///   cost       Σ (δ̇² + 0.05 ȧ²) Δt, only to make the plan smooth; the search stops at the first
///              iterate that satisfies every constraint.
/// Several initial guesses are tried (brake in lane, keep the speed,
/// swerve one lane left or right) until one converges. A converged plan is then *verified*
/// with the simulator's exact tests: the footprint, integrated every 0.01 s between the nodes,
/// against the agents' footprints and the drivable area. `exists` means a verified plan was
/// found: a collision-free, on-road plan within the plant's limits existed. Not finding one is
/// the verdict of a local search from a few starts with conservative shapes, not a proof that
/// none exists.

#include <string>
#include <vector>

#include "sim/drive/drive_runner.hpp"
#include "sim/drive/world.hpp"
#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

struct SafePlanSettings {
  double lead_time = 3.0;  ///< [s] the plan starts this long before the failure
  double horizon = 8.0;    ///< [s] the plan's length
  double step = 0.1;       ///< [s] between the NLP's nodes
  double margin = 0.1;     ///< [m] demanded of the covering circles and the road edges
  /// [s] a plan that completes a task (find_completing_plan) stays collision-free, on the road
  /// and within the task's goal this long past the time limit: neither a task completed into a
  /// collision nothing can avoid any more (boxed in a closing gap, say) nor a lane only passed
  /// through at the limit counts.
  double beyond_limit = 3.0;
  int max_iterations = 150;  ///< per start
  double tolerance = 1e-6;
  int print_level = 0;  ///< IPOPT's (0 silent … 12), to watch a search
};

/// Node k of a plan, at from_time + k·step.
struct PlanNode {
  double x = 0.0, y = 0.0, yaw = 0.0, v = 0.0, delta = 0.0, a = 0.0;
  double delta_rate = 0.0, jerk = 0.0;  ///< the inputs held until the next node
};

struct SafePlanVerdict {
  bool checked = false;     ///< false: not a safety failure, or nothing logged to start from
  bool exists = false;      ///< a verified collision-free, on-road plan was found
  double from_time = 0.0;   ///< [s] drive time the plan starts at
  double horizon = 0.0;     ///< [s]
  /// [m] the verified plan's smallest separating-axis gap to any agent over the horizon (a lower
  /// bound of the distance); only when `exists`.
  double separation = 0.0;
  int starts = 0;           ///< initial guesses tried
  std::string status;       ///< which guess succeeded, or why none did, in words
  std::vector<PlanNode> plan;  ///< the verified plan (empty unless `exists`)
  /// A timeout's search (find_completing_plan): where the plan had to end, in words ("in lane
  /// 1"); empty for a safety failure's.
  std::string goal;
  double beyond = 0.0;  ///< [s] how long past the limit that plan had to stay clear

  /// One sentence for the failure explanation.
  std::string sentence() const;
};

/// The search from `ego` at drive time `t0` in `world` (its road, the ego's vehicle parameters
/// and the agents, whose motion is a function of time). Throws std::invalid_argument for a
/// non-finite state or settings that make no horizon.
SafePlanVerdict find_safe_plan(const World& world, const PlantState& ego, double t0,
                               const SafePlanSettings& settings = {});

/// As find_safe_plan, and the plan must complete `scenario`'s task at the scenario's time limit:
/// its state at the limit within the task's goal (sim/scenario/success.hpp, TaskGoal), and the
/// verified plan's state there must pass the task's own rule (task_completed). The plan runs on
/// `beyond_limit` past the limit, still collision-free and within the goal (nodes about
/// `settings.step` apart, one on the limit); the verdict's horizon is the time to the limit.
/// Throws std::invalid_argument when t0 is not before the limit.
SafePlanVerdict find_completing_plan(const Scenario& scenario, const World& world, const PlantState& ego,
                                     double t0, const SafePlanSettings& settings = {});

/// For a finished drive of `scenario`: not checked for successes or a drive without a logged
/// cycle. A failure on safety: find_safe_plan from the last logged cycle at or before
/// end_time − lead_time; a timeout: find_completing_plan from the last one at or before
/// end_time − horizon. Both in the world spawned again from the drive's seed.
SafePlanVerdict check_failed_drive(const Scenario& scenario, const DriveResult& result,
                                   const SafePlanSettings& settings = {});

}  // namespace mpcb::sim

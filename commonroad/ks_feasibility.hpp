#pragma once
/// CommonRoad's kinematic feasibility check of a KS trajectory (feasibility_checker
/// .trajectory_feasibility; ../shared/COMMONROAD.md §7 item 5), re-implemented: for each pair of
/// consecutive states (x₀, x₁) an input u = (steering rate, acceleration) within the type's bounds
/// is sought that takes x₀ (as written, with its steering angle and velocity) to x₁ in one step of
/// the kinematic single-track model
///   ẋ = v cos ψ, ẏ = v sin ψ, δ̇ = u₁, v̇ = u₂, ψ̇ = v tan δ / (a + b)   (rear axle),
/// the written position being the rear axle + b·(cos ψ, sin ψ); |u₁| ≤ 0.4 rad/s, δ held inside
/// ±δ_max, u₂ ∈ [−a_max, a_max·min(1, v_switch/v)], v inside [v_min, v_max]. The pair is feasible iff
/// the best u leaves |Δx|, |Δy| < 0.02 m and |Δψ| < 0.03 rad after rounding to 4 decimals.
/// CommonRoad minimises with SLSQP from u = 0; here a projected Gauss–Newton from u = 0 (two
/// unknowns, box bounds) minimises the same error. Friction-circle limits are not modelled.

#include <array>
#include <vector>

#include "commonroad/vehicle_type.hpp"

namespace mpcb::commonroad {

/// One state of a KS trajectory as written in a solution file.
struct KsState {
  int time = 0;
  double x = 0.0, y = 0.0;
  double steering = 0.0;
  double velocity = 0.0;
  double orientation = 0.0;
};

struct FeasibilityReport {
  bool feasible = true;
  int first_infeasible = -1;  ///< step of the first infeasible transition's first state
  int infeasible_count = 0;
  double max_dx = 0.0, max_dy = 0.0, max_dpsi = 0.0;  ///< largest remaining errors
};

/// The best reachable error of one transition, {|Δx|, |Δy|, |Δψ|}.
std::array<double, 3> transition_error(const KsState& from, const KsState& to, const VehicleType& type, double dt);
FeasibilityReport check_ks_feasibility(const std::vector<KsState>& trajectory, const VehicleType& type, double dt);

}  // namespace mpcb::commonroad

#pragma once
/// Whether the plan the solver returned may be applied (docs/builder.md, "Trusting a plan").
///
/// C/GMRES tracks the optimality conditions; it does not guarantee them. A plan is trusted when
///  - the solver did not report a failure and every value of the predicted trajectory is finite,
///  - the residual ‖F‖ it tracks is at most `max_residual` (a plan far from optimal is a guess),
///  - over the first `horizon` seconds, no geometric safety row (term labels in `terms`: distance
///    to other road users, road bounds, obstacles; metres, margins included) exceeds zero by more
///    than `max_violation` (`max_bounds_violation` for the road edges), nor by 5 cm more than it
///    already does now: the plan does not drive into what the problem itself predicts.
/// What to apply instead is builder/minimal_risk.hpp's business; it judges its candidates with
/// the same rows (scan).

#include <map>
#include <span>
#include <string>
#include <vector>

#include "ocp/problem.hpp"
#include "solver/cgmres.hpp"

namespace mpcb::builder {

struct PlanCheckSettings {
  bool enabled = true;
  double max_residual = 1e3;
  double horizon = 2.0;        ///< [s] of the plan whose safety rows are checked
  int stage_stride = 5;        ///< every how many stages the rows are evaluated
  double max_violation = 0.5;  ///< [m] a checked row may exceed 0 by this much (the margins' 0.5 m)
  /// [m] the same for the road-edge rows (term "bounds"), whose margin is the builder's road
  /// margin (0.15 m): beyond it a corner of the footprint is off the road.
  double max_bounds_violation = 0.15;
  std::vector<std::string> terms = {"distance", "bounds", "obstacle"};
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct PlanVerdict {
  bool trusted = true;
  std::string reason;          ///< why not, in words ("" when trusted)
  double worst_violation = 0;  ///< [m] largest checked row over the checked stages (≤ 0: inside)
  /// Untrusted for a predicted intrusion only: the solver converged (residual, finite values),
  /// its plan is a candidate of the fallback.
  bool intrusion = false;
};

class PlanCheck {
 public:
  explicit PlanCheck(PlanCheckSettings settings);
  /// `z`: stage vectors [x_k; u_k], k = 0 … N, nz = problem.nz() per row, `stage_dt` apart.
  PlanVerdict check(const ocp::Problem& problem, std::span<const double> z, double stage_dt,
                    double residual, solver::Status status);

  /// Where a plan first intrudes further into a safety row: beyond max_violation, and more than
  /// 5 cm beyond where its stage 0 (the current state) already is (an ego already inside a margin
  /// is not condemned for being there, only for going deeper).
  struct Intrusion {
    int stage = -1;  ///< −1: none within the horizon
    int row = -1;
    double value = 0.0;
  };
  /// One pass over the checked safety rows of `z` in its first `horizon` seconds (every
  /// stage_stride stages).
  struct Scan {
    double worst = 0.0;  ///< the largest of them; −∞ when the problem has none
    Intrusion first;     ///< the first further intrusion
  };
  Scan scan(const ocp::Problem& problem, std::span<const double> z, double stage_dt, double horizon);
  /// The label of inequality row `row` of `problem` (after a scan of it).
  const std::string& label(const ocp::Problem& problem, int row);
  const PlanCheckSettings& settings() const { return settings_; }

 private:
  struct CheckedRows {
    std::vector<int> rows;
    std::vector<double> limits;       ///< each checked row's allowed violation
    std::vector<std::string> labels;  ///< of every inequality row, for the reason
  };
  const CheckedRows& rows_of(const ocp::Problem& problem);

  PlanCheckSettings settings_;
  std::map<const ocp::Problem*, CheckedRows> rows_;  ///< problems are cached: so are their rows
  std::vector<double> g_, threshold_;
};

}  // namespace mpcb::builder

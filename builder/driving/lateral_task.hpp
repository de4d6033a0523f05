#pragma once
/// Lateral task: the LK, Avoid and LC types and the rule that picks one from the task command.

#include "builder/aggregator.hpp"
#include "builder/primitive_pool.hpp"
#include "builder/selection_rule.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder::driving {

/// LK, Avoid, LC: their curvature block, the road edges (observed, road_margin inside) and the
/// target lane (task d_ref); Avoid the position of the obstacle the task names. LC with a
/// target vehicle reads its block (the request's reads_block).
void register_lateral_types(PrimitivePool& pool, const primitives::Config& config);

/// LK, Avoid or LC as the task says. LC keeps d_safe^lc to the nearest PV in the target lane
/// until the ego has merged (|d − d_ref| ≤ lc_merged_offset, latched until the target changes);
/// afterwards to the nearest one ahead of it. Run it after the agent rule.
class LateralTaskRule final : public SelectionRule {
 public:
  explicit LateralTaskRule(const AggregatorSettings& settings) : merged_offset_(settings.lc_merged_offset) {}
  std::string name() const override { return "lateral task"; }
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& set) override;
  void reset() override { merged_ = false; }

 private:
  double merged_offset_;
  bool merged_ = false;  // the current lane change has reached its target lane
  double merged_d_ref_ = 0.0;
};

}  // namespace mpcb::builder::driving

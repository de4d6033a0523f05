#pragma once
/// Longitudinal task: the CS, ACC and Stop types and the rule that picks one from the task command.

#include "builder/primitive_pool.hpp"
#include "builder/selection_rule.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder::driving {

/// CS (task v_ref), ACC (task gap, the lead's observed length; reads the lead's block, the
/// request's reads_block "pv/<slot>"), Stop (task s_stop).
void register_longitudinal_types(PrimitivePool& pool, const primitives::Config& config);

/// CS, ACC or Stop as the task says; ACC follows the PV the agent rule gave the lead (run it
/// after that rule). Throws std::invalid_argument when the lead is not observed or not a vehicle.
class LongitudinalTaskRule final : public SelectionRule {
 public:
  std::string name() const override { return "longitudinal task"; }
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& set) override;
};

}  // namespace mpcb::builder::driving

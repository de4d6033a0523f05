#pragma once
/// Safety primitives of observed agents: the PV, CV and PED types (one block per agent slot,
/// "pv/<slot>", "cv/<slot>", "ped/<slot>") and the rule that assigns the nearby agents to slots.

#include <utility>
#include <vector>

#include "builder/aggregator.hpp"
#include "builder/primitive_pool.hpp"
#include "builder/selection_rule.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder::driving {

/// PV (heading, length, width observed), CV (length, width; its heading is a state) and PED
/// (radius = half the observed width); each block's initial state from its agent's observation.
void register_agent_types(PrimitivePool& pool, const primitives::Config& config);

/// One request per considered agent: within consider_distance of the ego, nearest first, at most
/// max_parallel PV, max_crossing CV and max_pedestrians PED. ACC's lead is always considered (as
/// a PV, first); the obstacle the task avoids is left to Avoid. Requests are added by type (PV,
/// CV, PED), each by slot.
class AgentSafetyRule final : public SelectionRule {
 public:
  explicit AgentSafetyRule(const AggregatorSettings& settings) : settings_(settings) {}
  std::string name() const override { return "agents"; }
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& set) override;

 private:
  AggregatorSettings settings_;
  std::vector<std::pair<double, int>> candidates_;  // (distance, agent index), reused
  std::vector<int> kinds_;                          // per candidate: 0 PV, 1 CV, 2 PED; −1 left out
};

}  // namespace mpcb::builder::driving

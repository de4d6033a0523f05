#pragma once
/// The driving library: the eleven primitive types of Table I and the selection rules that pick
/// them, registered through the same public interface as a user's (PrimitivePool::add,
/// Aggregator::add_rule). One file per part: ego_model (KBM, DBM), lateral_task (LK, Avoid, LC),
/// longitudinal_task (CS, ACC, Stop), agent_safety (PV, CV, PED).

#include "builder/aggregator.hpp"
#include "builder/primitive_pool.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder::driving {

/// Registers KBM, DBM, LK, Avoid, LC, CS, ACC, Stop, PV, CV, PED, built from `config` (copied).
void register_types(PrimitivePool& pool, const primitives::Config& config);
/// Adds the rules, in this order: ego model, agents, lateral task, longitudinal task.
void register_rules(Aggregator& aggregator, const AggregatorSettings& settings);

}  // namespace mpcb::builder::driving

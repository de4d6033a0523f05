#pragma once
/// The Primitive Pool filled with the eleven driving primitives of Table I.

#include "builder/primitive_pool.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder {

/// Registers KBM, DBM, LK, Avoid, LC, CS, ACC, Stop, PED, PV, CV, built from `config` (which must
/// outlive the pool). References and observed values are parameters set every cycle.
void register_driving_primitives(PrimitivePool& pool, const primitives::Config& config);

}  // namespace mpcb::builder

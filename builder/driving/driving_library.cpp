#include "builder/driving/driving_library.hpp"

#include "builder/driving/agent_safety.hpp"
#include "builder/driving/ego_model.hpp"
#include "builder/driving/lateral_task.hpp"
#include "builder/driving/longitudinal_task.hpp"

namespace mpcb::builder::driving {

void register_types(PrimitivePool& pool, const primitives::Config& config) {
  register_ego_model_types(pool, config);
  register_lateral_types(pool, config);
  register_longitudinal_types(pool, config);
  register_agent_types(pool, config);
}

void register_rules(Aggregator& aggregator, const AggregatorSettings& settings) {
  settings.validate();
  aggregator.add_rule(std::make_unique<EgoModelRule>(settings));
  aggregator.add_rule(std::make_unique<AgentSafetyRule>(settings));
  aggregator.add_rule(std::make_unique<LateralTaskRule>(settings));
  aggregator.add_rule(std::make_unique<LongitudinalTaskRule>());
}

}  // namespace mpcb::builder::driving

#pragma once
/// Ego dynamics: the KBM and DBM types (both bring block "ego", primitives/ego_state.hpp) and the
/// rule that picks one by the measured speed.

#include "builder/aggregator.hpp"
#include "builder/primitive_pool.hpp"
#include "builder/selection_rule.hpp"
#include "primitives/config.hpp"

namespace mpcb::builder::driving {

/// KBM and DBM: their curvature block from the observation, the ego block's initial state from
/// the measured ego state.
void register_ego_model_types(PrimitivePool& pool, const primitives::Config& config);

/// KBM at or below kbm_max_speed, DBM above, switching only outside kbm_max_speed ± hysteresis.
class EgoModelRule final : public SelectionRule {
 public:
  explicit EgoModelRule(const AggregatorSettings& settings)
      : max_speed_(settings.kbm_max_speed), hysteresis_(settings.hysteresis) {}
  std::string name() const override { return "ego model"; }
  void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& set) override;
  void reset() override { kinematic_ = true; }

 private:
  double max_speed_, hysteresis_;
  bool kinematic_ = true;
};

}  // namespace mpcb::builder::driving

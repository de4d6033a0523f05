#include "builder/composer.hpp"

namespace mpcb::builder {

Composer::Composer(const PrimitivePool& pool, ocp::InputSpace inputs, ocp::Horizon horizon)
    : pool_(pool), inputs_(std::move(inputs)), horizon_(horizon) {
  key_.reserve(256);
}

ocp::Problem& Composer::compose(const PrimitiveSet& set, bool* built) {
  set.signature_into(key_);
  if (const auto it = cache_.find(key_); it != cache_.end()) {
    if (built) *built = false;
    return *it->second;
  }
  // O_t = {U, ((P_1 ⊕ P_2) ⊕ P_3) ⊕ …}
  ocp::Primitive composed;
  for (const PrimitiveRequest& r : set.requests) composed = composed + pool_.make(r);
  auto problem = std::make_unique<ocp::Problem>(composed, inputs_, horizon_);
  if (built) *built = true;
  return *cache_.emplace(key_, std::move(problem)).first->second;
}

}  // namespace mpcb::builder

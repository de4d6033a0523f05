#pragma once
/// The MPC Composer: folds ⊕ over the primitives of a set and closes the result into the problem
/// O_t. Problems are cached by the set's signature, so a set seen before is neither recomposed
/// nor reallocated: only its parameters and initial state change.

#include <map>
#include <memory>
#include <string>

#include "builder/primitive_pool.hpp"
#include "ocp/problem.hpp"

namespace mpcb::builder {

class Composer {
 public:
  /// Types come from `pool`, which must outlive the Composer.
  Composer(const PrimitivePool& pool, ocp::InputSpace inputs, ocp::Horizon horizon);
  // Problems hold their solver's references: they neither move nor copy with a Composer.
  Composer(const Composer&) = delete;
  Composer& operator=(const Composer&) = delete;

  /// The problem of `set`. `built` (optional) tells whether it was composed now or came from the
  /// cache. Throws std::invalid_argument (unknown primitive, incompatible set) with the names.
  ocp::Problem& compose(const PrimitiveSet& set, bool* built = nullptr);

  std::size_t cache_size() const { return cache_.size(); }

 private:
  const PrimitivePool& pool_;
  ocp::InputSpace inputs_;
  ocp::Horizon horizon_;
  std::map<std::string, std::unique_ptr<ocp::Problem>, std::less<>> cache_;
  std::string key_;  // reused signature buffer
};

}  // namespace mpcb::builder

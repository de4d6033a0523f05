#pragma once
/// A selection rule of the Aggregator: from the observation and the task command it adds the
/// requests of its primitives to the cycle's set. The Aggregator runs the registered rules in
/// order, each seeing what the rules before it added (the lane-change rule keeps its distance to
/// a vehicle the agent rule gave a slot). The driving library's rules are in builder/driving/;
/// a user adds theirs with Aggregator::add_rule.

#include <stdexcept>
#include <string>

#include "builder/observation.hpp"
#include "builder/primitive_set.hpp"
#include "builder/task_command.hpp"

namespace mpcb::builder {

/// The error a rule throws when it cannot serve the task: "[mpcb::builder::Aggregator] <what>".
inline std::invalid_argument selection_error(const std::string& what) {
  return std::invalid_argument("[mpcb::builder::Aggregator] " + what);
}

class SelectionRule {
 public:
  virtual ~SelectionRule() = default;
  /// For messages: "ego model", "speed zones".
  virtual std::string name() const = 0;
  /// Adds this cycle's requests to `set`. Throws std::invalid_argument when the task or the
  /// observation asks for something the rule cannot give (a lead vehicle that is not observed).
  virtual void select(const Observation& observation, const TaskCommand& task, PrimitiveSet& set) = 0;
  /// Forget what the rule keeps across cycles, as at the start of a new drive.
  virtual void reset() {}
};

}  // namespace mpcb::builder

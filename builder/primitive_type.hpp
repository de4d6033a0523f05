#pragma once
/// A primitive type: everything the Builder knows about one kind of primitive. It makes the
/// atomic primitive for a request (its {X, f, J, g, h}), and binds to each composed problem it is
/// part of: once, when the problem is first composed, the binding finds its parameters; every
/// cycle it writes them, and the initial state of the blocks it brings, from the observation and
/// the task command. The eleven primitives of Table I are types like any a user writes
/// (builder/driving/), registered in the Pool the same way.

#include <memory>
#include <span>
#include <string>

#include "builder/observation.hpp"
#include "builder/primitive_set.hpp"
#include "builder/task_command.hpp"
#include "ocp/primitive.hpp"
#include "ocp/problem.hpp"

namespace mpcb::builder {

/// What a binding reads in a cycle.
struct CycleInputs {
  const Observation& observation;
  const TaskCommand& task;          ///< as the Aggregator saw it (after gap acceptance)
  const PrimitiveRequest& request;  ///< this cycle's request of the instance (its agent may change)
};

/// One instance of a type in one composed problem.
class PrimitiveBinding {
 public:
  virtual ~PrimitiveBinding() = default;
  /// Writes the instance's parameters for this cycle into the problem's parameter vector.
  virtual void write_parameters(const CycleInputs& in, std::span<double> parameters) const = 0;
  /// Writes the initial state of the blocks the instance brings into x0 (the problem's layout).
  /// Types that bring no block keep this default.
  virtual void write_initial_state(const CycleInputs& /*in*/, std::span<double> /*x0*/) const {}
};

/// What an instance is to the driving problem; the Aggregator composes the requests in this
/// order (stable within one role), so that sets of the same shape share one signature.
enum class Role { kEgoModel, kLateral, kLongitudinal, kSafety, kUser };

class PrimitiveType {
 public:
  PrimitiveType(std::string name, Role role) : name_(std::move(name)), role_(role) {}
  virtual ~PrimitiveType() = default;
  PrimitiveType(const PrimitiveType&) = delete;
  PrimitiveType& operator=(const PrimitiveType&) = delete;

  /// The type name requests use ("PV", "SpeedZone").
  const std::string& name() const { return name_; }
  /// Where its instances go in the composition order. (That a set holds one ego model and at
  /// most one lateral and one longitudinal task is the primitives' exclusive groups' rule.)
  Role role() const { return role_; }

  /// The atomic primitive for a request, named request.instance_name().
  virtual ocp::Primitive make(const PrimitiveRequest& request) const = 0;
  /// The binding of the instance that is member `member` of `problem` (made by make()).
  virtual std::unique_ptr<PrimitiveBinding> bind(const ocp::Problem& problem, int member) const = 0;

 private:
  std::string name_;
  Role role_;
};

/// Look-ups for bindings, once per composed problem.
/// The index in problem.parameters() of parameter `name` of member `member`; throws
/// std::logic_error naming the instance and the parameter if it has none of that name.
int parameter_index(const ocp::Problem& problem, int member, const std::string& name);
/// The same, or −1 when the member has no such parameter.
int find_parameter_index(const ocp::Problem& problem, int member, const std::string& name);
/// The offset in x of block `block`, which member `member` must bring; throws std::logic_error
/// otherwise.
int block_offset(const ocp::Problem& problem, int member, const std::string& block);
/// The offset in x of the one block member `member` brings; throws std::logic_error when it
/// brings none or several.
int block_offset(const ocp::Problem& problem, int member);

}  // namespace mpcb::builder

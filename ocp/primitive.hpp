#pragma once
/// An MPC primitive P = {X, f, J, g, h} and the composition operator ⊕ (paper, Algorithm 1).
///
/// A primitive brings named state blocks X with their dynamics f, and adds stage and terminal
/// cost terms J, inequality constraints g ≤ 0 and equality constraints h = 0. Any of these may be
/// empty. Terms read variables by name, "block.variable" for states and "u.name" for inputs, and
/// may read blocks the primitive does not bring (ACC reads "pv/7.x"); names are resolved to
/// indices only when a composition is closed into a Problem.
///
/// A composed primitive is the ordered list of the atomic primitives it was made of, which is
/// exactly Algorithm 1: X_ij = X_i × X_j, f stacked, J summed, g and h stacked, all in member
/// order, and the empty primitive ∅ is the empty list.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocp/function.hpp"

namespace mpcb::ocp {

/// The name of the block that holds the inputs: term arguments "u.<input name>".
inline constexpr const char* kInputBlock = "u";

/// One term: a Function and the names of the variables it reads, in argument order.
struct Term {
  std::string label;
  std::shared_ptr<const Function> function;
  std::vector<std::string> args;
};

/// A state block a primitive brings, and its dynamics dx/dt = f: one or more parts, each a Term
/// whose outputs are the derivatives of the next variables in order (one output per variable in
/// all). A model written in parts gives each group of rows only the arguments it reads, and a
/// solver differentiates each part in those directions only: second-order AD costs about the
/// square of the directions.
struct StateBlock {
  std::string name;
  std::vector<std::string> variables;
  std::vector<Term> dynamics;
};

/// One part of a block's dynamics (Primitive::add_block).
struct DynamicsPart {
  std::shared_ptr<const Function> function;
  std::vector<std::string> args;
};

/// The description of one atomic primitive. Immutable once it is part of a composition.
struct PrimitiveDefinition {
  std::string name;
  /// A composition holds at most one member of each non-empty group (the driving library's
  /// groups: its ego models, its lateral and its longitudinal tasks). Empty: no limit.
  std::string exclusive_group;
  std::vector<StateBlock> blocks;
  std::vector<Term> stage_costs;
  std::vector<Term> terminal_costs;
  std::vector<Term> inequalities;
  std::vector<Term> equalities;
  std::vector<std::string> parameter_names;
  std::vector<double> parameter_defaults;

  int num_inequalities() const;
  int num_equalities() const;
};

class Primitive {
 public:
  /// The empty primitive ∅.
  Primitive() = default;
  /// A new atomic primitive without elements; fill it with the add_* functions.
  explicit Primitive(std::string name, std::string exclusive_group = {});

  /// Adds a parameter (reference, weight, observed value) and returns its index in the `p`
  /// array every term of this primitive receives. Values change per cycle on the Problem.
  int add_parameter(const std::string& name, double default_value);
  Primitive& add_block(std::string name, std::vector<std::string> variables,
                       std::shared_ptr<const Function> dynamics, std::vector<std::string> args);
  /// A block whose dynamics come in parts (StateBlock): part i gives the derivatives of the
  /// variables after those of parts 0 … i − 1; their outputs add up to the variables.
  Primitive& add_block(std::string name, std::vector<std::string> variables,
                       std::vector<DynamicsPart> parts);
  Primitive& add_stage_cost(std::string label, std::shared_ptr<const Function> f,
                            std::vector<std::string> args);
  Primitive& add_terminal_cost(std::string label, std::shared_ptr<const Function> f,
                               std::vector<std::string> args);
  Primitive& add_inequality(std::string label, std::shared_ptr<const Function> g,
                            std::vector<std::string> args);
  Primitive& add_equality(std::string label, std::shared_ptr<const Function> h,
                          std::vector<std::string> args);

  /// P_i ⊕ P_j. Throws std::invalid_argument naming both primitives if they bring the same block.
  friend Primitive operator+(const Primitive& a, const Primitive& b);

  bool empty() const { return members_.empty(); }
  /// The atomic primitives, in composition order.
  std::span<const std::shared_ptr<const PrimitiveDefinition>> members() const { return members_; }
  /// Names of the members joined by " ⊕ ", for messages.
  std::string describe() const;

 private:
  PrimitiveDefinition& atomic(const char* caller);
  std::vector<std::shared_ptr<const PrimitiveDefinition>> members_;
};

/// P_1 ⊕ P_2 ⊕ … folded left, as the paper's Composer does (eq. 9).
Primitive compose(std::span<const Primitive> primitives);

}  // namespace mpcb::ocp

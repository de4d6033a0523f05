#include "ocp/primitive.hpp"

#include <stdexcept>
#include <unordered_map>

namespace mpcb::ocp {

namespace {
int total_outputs(const std::vector<Term>& terms) {
  int n = 0;
  for (const Term& t : terms) n += t.function->num_outputs();
  return n;
}

void check_term(const std::string& primitive, const std::string& kind, const Term& t) {
  const std::string where = "[mpcb::ocp::Primitive] " + kind + " '" + t.label + "' of primitive '" +
                            primitive + "'";
  if (!t.function) throw std::invalid_argument(where + " has no function");
  if (static_cast<int>(t.args.size()) != t.function->num_args()) {
    throw std::invalid_argument(where + " names " + std::to_string(t.args.size()) +
                                " arguments but its function reads " +
                                std::to_string(t.function->num_args()));
  }
  for (const std::string& a : t.args) {
    const auto dot = a.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == a.size()) {
      throw std::invalid_argument(where + " reads '" + a +
                                  "', which is not of the form block.variable");
    }
  }
}
}  // namespace

int PrimitiveDefinition::num_inequalities() const { return total_outputs(inequalities); }
int PrimitiveDefinition::num_equalities() const { return total_outputs(equalities); }

Primitive::Primitive(std::string name, std::string exclusive_group) {
  if (name.empty()) throw std::invalid_argument("[mpcb::ocp::Primitive] a primitive needs a name");
  auto def = std::make_shared<PrimitiveDefinition>();
  def->name = std::move(name);
  def->exclusive_group = std::move(exclusive_group);
  members_.push_back(std::move(def));
}

PrimitiveDefinition& Primitive::atomic(const char* caller) {
  if (members_.size() != 1) {
    throw std::logic_error(std::string("[mpcb::ocp::Primitive::") + caller +
                           "] elements are added to an atomic primitive, not to '" + describe() +
                           "'");
  }
  // Copy on write: a definition already shared with a composition stays as it was composed.
  if (members_.front().use_count() > 1) {
    members_.front() = std::make_shared<PrimitiveDefinition>(*members_.front());
  }
  return const_cast<PrimitiveDefinition&>(*members_.front());
}

int Primitive::add_parameter(const std::string& name, double default_value) {
  PrimitiveDefinition& d = atomic("add_parameter");
  for (const std::string& n : d.parameter_names) {
    if (n == name) {
      throw std::invalid_argument("[mpcb::ocp::Primitive::add_parameter] primitive '" + d.name +
                                  "' has parameter '" + name + "' twice");
    }
  }
  d.parameter_names.push_back(name);
  d.parameter_defaults.push_back(default_value);
  return static_cast<int>(d.parameter_names.size()) - 1;
}

Primitive& Primitive::add_block(std::string name, std::vector<std::string> variables,
                                std::shared_ptr<const Function> dynamics,
                                std::vector<std::string> args) {
  std::vector<DynamicsPart> parts;
  parts.push_back(DynamicsPart{std::move(dynamics), std::move(args)});
  return add_block(std::move(name), std::move(variables), std::move(parts));
}

Primitive& Primitive::add_block(std::string name, std::vector<std::string> variables,
                                std::vector<DynamicsPart> parts) {
  PrimitiveDefinition& d = atomic("add_block");
  const std::string where = "[mpcb::ocp::Primitive::add_block] block '" + name +
                            "' of primitive '" + d.name + "'";
  if (name.empty() || name == kInputBlock || name.find('.') != std::string::npos) {
    throw std::invalid_argument(where + ": a block name is not empty, not '" +
                                std::string(kInputBlock) + "' and has no '.'");
  }
  if (variables.empty()) throw std::invalid_argument(where + " has no variables");
  for (std::size_t i = 0; i < variables.size(); ++i) {
    for (std::size_t j = i + 1; j < variables.size(); ++j) {
      if (variables[i] == variables[j]) {
        throw std::invalid_argument(where + " names variable '" + variables[i] + "' twice");
      }
    }
  }
  for (const StateBlock& b : d.blocks) {
    if (b.name == name) throw std::invalid_argument(where + " is brought twice");
  }
  if (parts.empty()) throw std::invalid_argument(where + " has no dynamics");
  std::vector<Term> terms;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string label = parts.size() == 1 ? "f[" + name + "]" : "f[" + name + "] part " + std::to_string(i);
    Term f{label, std::move(parts[i].function), std::move(parts[i].args)};
    check_term(d.name, "dynamics", f);
    terms.push_back(std::move(f));
  }
  if (total_outputs(terms) != static_cast<int>(variables.size())) {
    throw std::invalid_argument(where + " has " + std::to_string(variables.size()) +
                                " variables but its dynamics give " +
                                std::to_string(total_outputs(terms)) + " derivatives");
  }
  d.blocks.push_back(StateBlock{std::move(name), std::move(variables), std::move(terms)});
  return *this;
}

Primitive& Primitive::add_stage_cost(std::string label, std::shared_ptr<const Function> f,
                                     std::vector<std::string> args) {
  PrimitiveDefinition& d = atomic("add_stage_cost");
  Term t{std::move(label), std::move(f), std::move(args)};
  check_term(d.name, "stage cost", t);
  if (t.function->num_outputs() != 1) {
    throw std::invalid_argument("[mpcb::ocp::Primitive::add_stage_cost] cost '" + t.label +
                                "' of primitive '" + d.name + "' must be scalar");
  }
  d.stage_costs.push_back(std::move(t));
  return *this;
}

Primitive& Primitive::add_terminal_cost(std::string label, std::shared_ptr<const Function> f,
                                        std::vector<std::string> args) {
  PrimitiveDefinition& d = atomic("add_terminal_cost");
  Term t{std::move(label), std::move(f), std::move(args)};
  check_term(d.name, "terminal cost", t);
  if (t.function->num_outputs() != 1) {
    throw std::invalid_argument("[mpcb::ocp::Primitive::add_terminal_cost] cost '" + t.label +
                                "' of primitive '" + d.name + "' must be scalar");
  }
  for (const std::string& a : t.args) {
    if (a.rfind(std::string(kInputBlock) + ".", 0) == 0) {
      throw std::invalid_argument("[mpcb::ocp::Primitive::add_terminal_cost] cost '" + t.label +
                                  "' of primitive '" + d.name + "' reads input '" + a +
                                  "'; a terminal cost reads states only");
    }
  }
  d.terminal_costs.push_back(std::move(t));
  return *this;
}

Primitive& Primitive::add_inequality(std::string label, std::shared_ptr<const Function> g,
                                     std::vector<std::string> args) {
  PrimitiveDefinition& d = atomic("add_inequality");
  Term t{std::move(label), std::move(g), std::move(args)};
  check_term(d.name, "inequality", t);
  d.inequalities.push_back(std::move(t));
  return *this;
}

Primitive& Primitive::add_equality(std::string label, std::shared_ptr<const Function> h,
                                   std::vector<std::string> args) {
  PrimitiveDefinition& d = atomic("add_equality");
  Term t{std::move(label), std::move(h), std::move(args)};
  check_term(d.name, "equality", t);
  d.equalities.push_back(std::move(t));
  return *this;
}

Primitive operator+(const Primitive& a, const Primitive& b) {
  // X_i × X_j must be a product of distinct blocks.
  std::unordered_map<std::string, const std::string*> owner;
  for (const auto& m : a.members_) {
    for (const StateBlock& blk : m->blocks) owner.emplace(blk.name, &m->name);
  }
  for (const auto& m : b.members_) {
    for (const StateBlock& blk : m->blocks) {
      const auto it = owner.find(blk.name);
      if (it != owner.end()) {
        throw std::invalid_argument("[mpcb::ocp::operator+] block '" + blk.name +
                                    "' is brought by both '" + *it->second + "' and '" + m->name +
                                    "'");
      }
    }
  }
  Primitive r;
  r.members_.reserve(a.members_.size() + b.members_.size());
  r.members_.insert(r.members_.end(), a.members_.begin(), a.members_.end());
  r.members_.insert(r.members_.end(), b.members_.begin(), b.members_.end());
  return r;
}

std::string Primitive::describe() const {
  if (members_.empty()) return "∅";
  std::string s;
  for (const auto& m : members_) {
    if (!s.empty()) s += " ⊕ ";
    s += m->name;
  }
  return s;
}

Primitive compose(std::span<const Primitive> primitives) {
  Primitive acc;
  for (const Primitive& p : primitives) acc = acc + p;
  return acc;
}

}  // namespace mpcb::ocp

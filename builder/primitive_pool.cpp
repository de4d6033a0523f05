#include "builder/primitive_pool.hpp"

#include <stdexcept>

namespace mpcb::builder {

void PrimitivePool::add(const std::string& type, Factory factory) {
  if (type.empty() || !factory) {
    throw std::invalid_argument("[mpcb::builder::PrimitivePool::add] a type needs a name and a factory");
  }
  if (!factories_.emplace(type, std::move(factory)).second) {
    throw std::invalid_argument("[mpcb::builder::PrimitivePool::add] primitive type '" + type +
                                "' is registered already");
  }
}

std::vector<std::string> PrimitivePool::types() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

ocp::Primitive PrimitivePool::make(const PrimitiveRequest& request) const {
  const auto it = factories_.find(request.type);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& [name, factory] : factories_) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("[mpcb::builder::PrimitivePool] unknown primitive '" + request.type +
                                "'; the pool has: " + known);
  }
  ocp::Primitive p = it->second(request);
  if (p.members().size() != 1 || p.members().front()->name != request.instance_name()) {
    throw std::logic_error("[mpcb::builder::PrimitivePool] factory of '" + request.type +
                           "' made '" + p.describe() + "', expected one primitive named '" +
                           request.instance_name() + "'");
  }
  return p;
}

}  // namespace mpcb::builder

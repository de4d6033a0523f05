#include "builder/primitive_pool.hpp"

#include <stdexcept>

namespace mpcb::builder {

void PrimitivePool::add(std::shared_ptr<const PrimitiveType> type) {
  if (!type || type->name().empty()) {
    throw std::invalid_argument("[mpcb::builder::PrimitivePool::add] a type needs a name");
  }
  const std::string name = type->name();
  if (!types_.emplace(name, std::move(type)).second) {
    throw std::invalid_argument("[mpcb::builder::PrimitivePool::add] primitive type '" + name +
                                "' is registered already");
  }
}

std::vector<std::string> PrimitivePool::types() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : types_) names.push_back(name);
  return names;
}

const PrimitiveType& PrimitivePool::type(const std::string& name) const {
  const auto it = types_.find(name);
  if (it == types_.end()) {
    std::string known;
    for (const auto& [n, t] : types_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("[mpcb::builder::PrimitivePool] unknown primitive '" + name +
                                "'; the pool has: " + known);
  }
  return *it->second;
}

ocp::Primitive PrimitivePool::make(const PrimitiveRequest& request) const {
  ocp::Primitive p = type(request.type).make(request);
  if (p.members().size() != 1 || p.members().front()->name != request.instance_name()) {
    throw std::logic_error("[mpcb::builder::PrimitivePool] type '" + request.type + "' made '" +
                           p.describe() + "', expected one primitive named '" +
                           request.instance_name() + "'");
  }
  return p;
}

}  // namespace mpcb::builder

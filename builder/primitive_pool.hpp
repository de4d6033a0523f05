#pragma once
/// The Primitive Pool: factories of primitives by type name. The driving primitives of Table I are
/// registered by `register_driving_primitives`; users register their own the same way.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "builder/primitive_set.hpp"
#include "ocp/primitive.hpp"

namespace mpcb::builder {

class PrimitivePool {
 public:
  /// Makes the primitive for a request; it must be named request.instance_name().
  using Factory = std::function<ocp::Primitive(const PrimitiveRequest&)>;

  /// Registers a factory; throws std::invalid_argument if the type is registered already.
  void add(const std::string& type, Factory factory);
  bool contains(const std::string& type) const { return factories_.count(type) != 0; }
  std::vector<std::string> types() const;

  /// Throws std::invalid_argument naming the type and the registered ones if it is unknown.
  ocp::Primitive make(const PrimitiveRequest& request) const;

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace mpcb::builder

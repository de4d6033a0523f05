#pragma once
/// The Primitive Pool: the registered primitive types, by name. The driving library registers
/// the eleven of Table I (builder/driving/driving_library.hpp); a user registers their own the
/// same way, before the first cycle.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "builder/primitive_type.hpp"

namespace mpcb::builder {

class PrimitivePool {
 public:
  /// Registers a type; throws std::invalid_argument if its name is taken or it is null.
  void add(std::shared_ptr<const PrimitiveType> type);
  bool contains(const std::string& type) const { return types_.count(type) != 0; }
  std::vector<std::string> types() const;

  /// Throws std::invalid_argument naming the type and the registered ones if it is unknown.
  const PrimitiveType& type(const std::string& name) const;
  /// The primitive for a request; throws std::logic_error if the type made something not named
  /// request.instance_name().
  ocp::Primitive make(const PrimitiveRequest& request) const;

 private:
  std::map<std::string, std::shared_ptr<const PrimitiveType>, std::less<>> types_;
};

}  // namespace mpcb::builder

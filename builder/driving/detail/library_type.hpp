#pragma once
/// The driving library's types: a PrimitiveType whose make and bind are two functions, so that
/// each of the eleven is a registration line beside its binding.

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "builder/primitive_type.hpp"

namespace mpcb::builder::driving {

class LibraryType final : public PrimitiveType {
 public:
  using Maker = std::function<ocp::Primitive(const PrimitiveRequest&)>;
  using Binder = std::function<std::unique_ptr<PrimitiveBinding>(const ocp::Problem&, int member)>;
  LibraryType(std::string name, Role role, Maker make, Binder bind)
      : PrimitiveType(std::move(name), role), make_(std::move(make)), bind_(std::move(bind)) {}

  ocp::Primitive make(const PrimitiveRequest& request) const override { return make_(request); }
  std::unique_ptr<PrimitiveBinding> bind(const ocp::Problem& problem, int member) const override {
    return bind_(problem, member);
  }

 private:
  Maker make_;
  Binder bind_;
};

}  // namespace mpcb::builder::driving

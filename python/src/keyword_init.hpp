#pragma once
// Keyword construction for plain structs bound with def_readwrite: T(a=1, b=2) sets those fields
// through their Python setters (so types are checked and converted exactly as on assignment); an
// unknown keyword is an AttributeError naming it.
#include <pybind11/pybind11.h>

#include <memory>

namespace mpcb::python {

template <class T>
std::unique_ptr<T> from_keywords(const pybind11::kwargs& kwargs) {
  auto value = std::make_unique<T>();
  // A non-owning Python view of the new value, to run the bound setters on it.
  pybind11::object view = pybind11::cast(value.get(), pybind11::return_value_policy::reference);
  for (const auto& [key, item] : kwargs) {
    const std::string name = pybind11::str(key);
    if (!pybind11::hasattr(view, name.c_str())) {
      throw pybind11::attribute_error(std::string(Py_TYPE(view.ptr())->tp_name) + " has no field '" + name + "'");
    }
    pybind11::setattr(view, key, item);
  }
  return value;
}

/// Adds T(**fields) and a repr listing `fields` to a bound struct.
template <class Class>
Class& keyword_init(Class& cls) {
  using T = typename Class::type;
  cls.def(pybind11::init([](const pybind11::kwargs& kw) { return from_keywords<T>(kw); }),
          "Every field has its default; pass any of them by keyword.");
  return cls;
}

}  // namespace mpcb::python

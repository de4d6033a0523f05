#pragma once
/// The hook through which C++ code makes its own primitive types and selection rules available to
/// the Python module mpcbuilder (docs/python.md, "C++ user primitives").
///
/// A user primitive stays C++ (its terms run per stage, inside the real-time loop); what crosses to
/// Python is this value: a name and a function that registers the types and rules in a builder,
/// exactly as C++ code registers them (PrimitivePool::add, Aggregator::add_rule). A pybind11 module
/// of the user's returns one; mpcbuilder.MpcBuilder(extensions=[...]) and mpcbuilder.run(...,
/// extensions=[...]) call it on every builder they make (one per drive in a batch, from worker
/// threads without the GIL: it must not touch Python).
///
///   PYBIND11_MODULE(my_primitives, m) {
///     pybind11::module_::import("mpcbuilder");  // registers the Extension type
///     m.attr("extension") = mpcb::python::Extension{"MyZone", [](mpcb::builder::MpcBuilder& b) {
///       my::register_my_zone(b);
///     }};
///   }

#include <functional>
#include <string>

#include "builder/mpc_builder.hpp"

namespace mpcb::python {

struct Extension {
  std::string name;                                       ///< for messages and repr
  std::function<void(builder::MpcBuilder&)> install;      ///< registers types and rules
};

}  // namespace mpcb::python

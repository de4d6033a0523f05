#pragma once
// nlohmann::json values as Python objects (dict, list, str, int, float, bool, None), for the
// summaries and replay logs the C++ readers validate.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace mpcb::python {

pybind11::object to_python(const nlohmann::json& value);

}  // namespace mpcb::python

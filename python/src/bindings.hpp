#pragma once
// The parts of the module mpcbuilder._core, one binding function per file.
#include <pybind11/pybind11.h>

namespace mpcb::python {

void bind_configuration(pybind11::module_& m);  // configuration.cpp
void bind_problem(pybind11::module_& m);        // problem.cpp
void bind_solver(pybind11::module_& m);         // solver.cpp
void bind_observation(pybind11::module_& m);    // observation.cpp
void bind_builder(pybind11::module_& m);        // builder.cpp
void bind_batch(pybind11::module_& m);          // batch.cpp

}  // namespace mpcb::python

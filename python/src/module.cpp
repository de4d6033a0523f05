// mpcbuilder._core: the C++ part of the Python module (docs/python.md). The package
// python/mpcbuilder/__init__.py adds the composition syntax (kbm + lk + cs + pv(0)), run() and
// load() on top.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "mpc-builder from Python: compose primitives, solve with C/GMRES, drive the Builder, run batches.";
  mpcb::python::bind_configuration(m);
  mpcb::python::bind_problem(m);
  mpcb::python::bind_solver(m);
  mpcb::python::bind_observation(m);
  mpcb::python::bind_builder(m);
  mpcb::python::bind_batch(m);
}

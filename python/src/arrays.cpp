#include "arrays.hpp"

#include <stdexcept>
#include <string>

namespace mpcb::python {

std::vector<double> vector_argument(const pybind11::handle& value, long size, const char* what) {
  // forcecast: ints and float32 convert; a non-numeric input raises TypeError/ValueError here.
  const auto a = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>::ensure(value);
  if (!a) throw pybind11::type_error(std::string(what) + ": expected an array of numbers");
  if (a.ndim() != 1 || a.shape(0) != size) {
    std::string shape;
    for (pybind11::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw std::invalid_argument(std::string(what) + ": expected shape (" + std::to_string(size) + ",), got (" +
                                shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  return {a.data(), a.data() + size};
}

}  // namespace mpcb::python

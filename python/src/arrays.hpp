#pragma once
// NumPy arrays over C++ buffers without a copy: the array keeps `owner` (the Python object that
// owns the buffer) alive, so a view outlives neither its data nor its object.
#include <pybind11/numpy.h>

#include <algorithm>
#include <vector>

namespace mpcb::python {

/// rows × cols doubles at `data`, row stride `row_stride` doubles; read-only unless `writable`.
inline pybind11::array_t<double> matrix_view(const double* data, long rows, long cols, long row_stride,
                                             pybind11::handle owner, bool writable = false) {
  pybind11::array_t<double> a({rows, cols},
                              {row_stride * static_cast<long>(sizeof(double)), static_cast<long>(sizeof(double))},
                              data, owner);
  if (!writable) a.attr("flags").attr("writeable") = false;
  return a;
}

inline pybind11::array_t<double> vector_view(const double* data, long size, pybind11::handle owner,
                                             bool writable = false) {
  pybind11::array_t<double> a({size}, {static_cast<long>(sizeof(double))}, data, owner);
  if (!writable) a.attr("flags").attr("writeable") = false;
  return a;
}

/// A copy (for buffers the next call overwrites or reallocates).
inline pybind11::array_t<double> matrix_copy(const double* data, long rows, long cols) {
  pybind11::array_t<double> a({rows, cols});
  std::copy(data, data + rows * cols, a.mutable_data());
  return a;
}

/// The entries of a 1-D float array (or any sequence of numbers), checked to have `size` of them.
std::vector<double> vector_argument(const pybind11::handle& value, long size, const char* what);

}  // namespace mpcb::python

// Checks shared by the bindings: arrays' shapes in messages, numeric dtypes.
#pragma once

#include <pybind11/numpy.h>

#include <string>

#include "rvc/error.hpp"

namespace rvc::bindings {

// "(H, W)" / "(N,)" for messages.
inline std::string shape_of(const pybind11::array& a) {
  std::string s = "(";
  for (pybind11::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// `h` as an array of a numeric or bool dtype, or InvalidInput naming `name`.
inline pybind11::array as_numeric(pybind11::handle h, const char* name) {
  pybind11::array a = pybind11::array::ensure(h);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(str(name, " must be an array"));
  }
  const char k = a.dtype().kind();
  if (k != 'f' && k != 'i' && k != 'u' && k != 'b')
    throw InvalidInput(str(name, " must be numeric, got dtype ", std::string(pybind11::str(a.dtype()))));
  return a;
}

using DoubleRows = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// (N, cols) values as C-contiguous doubles (no copy for float64 input).
inline DoubleRows as_rows(pybind11::handle h, const char* name, pybind11::ssize_t cols) {
  const pybind11::array a = as_numeric(h, name);
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw InvalidInput(str(name, " must have shape (N, ", cols, "), got ", shape_of(a)));
  return DoubleRows::ensure(a);
}

}  // namespace rvc::bindings

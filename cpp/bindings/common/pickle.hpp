// Pickling of rvc's value types (multiprocessing, Dask, joblib send them between
// processes): the state is a tuple of the members, vectors as numpy arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "rvc/error.hpp"

namespace rvc::bindings {

namespace py = pybind11;

template <class T>
py::array_t<T> state_array(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

template <class T>
std::vector<T> state_vector(const py::handle& h) {
  const auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a) throw py::error_already_set();
  return std::vector<T>(a.data(), a.data() + a.size());
}

/// The state tuple of `type`, checked for its length before it is read.
inline py::tuple state_tuple(const py::tuple& t, std::size_t size, const char* type) {
  if (t.size() != size)
    throw InvalidInput(str("cannot unpickle ", type, ": its state has ", t.size(), " entries, ", size, " expected"));
  return t;
}

}  // namespace rvc::bindings

// rvc's C++ errors raised as the Python exceptions of rvc.errors.
#pragma once

#include <pybind11/pybind11.h>

#include "rvc/error.hpp"

namespace rvc::bindings {

/// Translates rvc::InvalidInput, Infeasible, Unreachable and Error thrown by this extension
/// module's functions into rvc.InvalidInputError, InfeasibleTrajectoryError,
/// UnreachablePoseError and Error (defined in Python, shared by every extension module).
inline void register_errors() {
  namespace py = pybind11;
  const py::module_ errors = py::module_::import("rvc.errors");
  // Types live until interpreter exit; the handles are kept for the translator.
  static py::handle error = py::object(errors.attr("Error")).release();
  static py::handle invalid = py::object(errors.attr("InvalidInputError")).release();
  static py::handle infeasible = py::object(errors.attr("InfeasibleTrajectoryError")).release();
  static py::handle unreachable = py::object(errors.attr("UnreachablePoseError")).release();
  py::register_local_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rvc::InvalidInput& e) {
      PyErr_SetString(invalid.ptr(), e.what());
    } catch (const rvc::Infeasible& e) {
      PyErr_SetString(infeasible.ptr(), e.what());
    } catch (const rvc::Unreachable& e) {
      PyErr_SetString(unreachable.ptr(), e.what());
    } catch (const rvc::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
}

}  // namespace rvc::bindings

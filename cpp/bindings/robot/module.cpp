// The extension module rvc._robot: robot kinematics.
#include <pybind11/pybind11.h>

#include "../common/errors.hpp"

namespace rvc::bindings {
void bind_ur5(pybind11::module_& m);
}

PYBIND11_MODULE(_robot, m) {
  m.doc() = "rvc C++ core: robot kinematics (the UR5: FK, Jacobian, analytic and numeric IK).";
  rvc::bindings::register_errors();
  rvc::bindings::bind_ur5(m);
}

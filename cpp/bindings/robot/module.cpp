// The extension module rvc._robot: robot kinematics.
#include <pybind11/pybind11.h>

#include "../common/errors.hpp"
#include "robot.hpp"

PYBIND11_MODULE(_robot, m) {
  m.doc() = "rvc C++ core: robot kinematics (serial chains from DH tables and URDF files, the UR arms).";
  rvc::bindings::register_errors();
  rvc::bindings::bind_serial_robot(m);
  rvc::bindings::bind_universal_robot(m);
}

// The extension module rvc._rvc: error types and one submodule per C++ module.
#include <pybind11/pybind11.h>

#include "rvc/error.hpp"

namespace py = pybind11;

void bind_traj(py::module_& m);
void bind_robot(py::module_& m);
void bind_vision(py::module_& m);
void bind_image(py::module_& m);
void bind_pose(py::module_& m);
void bind_camera(py::module_& m);

namespace {

// Creates rvc.<name> deriving from `bases` (a type or a tuple of types). The module keeps
// a reference; the returned handle is borrowed from it (types live until interpreter exit).
py::handle new_exception(py::module_& m, const char* name, py::handle bases, const char* doc) {
  const std::string qualified = std::string("rvc.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::reinterpret_steal<py::object>(type);
  return type;
}

}  // namespace

PYBIND11_MODULE(_rvc, m) {
  m.doc() = "rvc C++ core: trajectory planning (traj), robot kinematics (robot) and vision (vision).";

  static py::handle error = new_exception(m, "Error", PyExc_Exception, "Base of every rvc error.");
  static py::handle invalid = new_exception(
      m, "InvalidInputError", py::make_tuple(error, py::handle(PyExc_ValueError)),
      "Malformed input: NaN, inf, wrong shapes, bad keyword combinations.");
  static py::handle infeasible = new_exception(
      m, "InfeasibleTrajectoryError", py::make_tuple(error, py::handle(PyExc_ValueError)),
      "Well-formed input that no trajectory of the requested kind satisfies.");
  static py::handle unreachable =
      new_exception(m, "UnreachablePoseError", error, "A pose outside the robot's reach.");

  py::register_exception_translator([](std::exception_ptr p) {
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

  py::module_ traj = m.def_submodule("traj", "Joint-space trajectories.");
  bind_traj(traj);
  py::module_ robot = m.def_submodule("robot", "Robot kinematics.");
  bind_robot(robot);
  py::module_ vision = m.def_submodule("vision", "3D and 2D vision: clouds, meshes, PCA, fitting, boundaries, images, camera pose.");
  bind_vision(vision);
  bind_image(vision);
  bind_pose(vision);
  bind_camera(vision);
}

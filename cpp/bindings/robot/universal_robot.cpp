// Bindings of rvc/robot/universal_robot.hpp: the UR arms and their analytic IK.
#include "rvc/robot/universal_robot.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <limits>

#include "robot.hpp"

namespace rvc::bindings {

using robot::SerialRobot;
using robot::UniversalRobot;
using robot::Vector6d;

namespace {

struct IkBatch {
  py::array_t<double> solutions;
  py::array_t<int> counts;
};

UniversalRobot make(const std::string& model, const std::optional<ArrayLike>& tool,
                    const std::optional<ArrayLike>& limits, const std::optional<ArrayLike>& base) {
  Vector6d lo = Vector6d::Constant(-2 * M_PI), hi = Vector6d::Constant(2 * M_PI);
  if (const auto l = as_limits(limits, 6)) lo = l->first, hi = l->second;
  return UniversalRobot(robot::ur_model(model), one_pose(tool, "tool"), lo, hi, one_pose(base, "base"));
}

Vector6d vec6(const DoubleArray& q, const char* name) {
  if (configurations(q, 6, name).second) throw InvalidInput(str(name, " must be one configuration (6,)"));
  return Eigen::Map<const Vector6d>(q.data());
}

Eigen::Isometry3d single_pose(const DoubleArray& T, const char* what) {
  if (poses(T, "T").second) throw InvalidInput(str(what, " takes one pose (4, 4); use ik_batch for (N, 4, 4)"));
  return pose_at(T, 0);
}

}  // namespace

void bind_universal_robot(py::module_& m) {
  py::class_<IkBatch>(m, "IkBatch", "Analytic IK of N poses: solutions (N, 8, 6) padded with NaN, counts (N,).")
      .def_readonly("solutions", &IkBatch::solutions, "(N, 8, 6): the first counts[i] rows of solutions[i] are valid.")
      .def_readonly("counts", &IkBatch::counts, "(N,) number of solutions per pose (0: unreachable).")
      .def("__repr__", [](const IkBatch& b) { return str("IkBatch(poses=", b.counts.size(), ")"); });

  py::class_<UniversalRobot, SerialRobot>(m, "UniversalRobot", R"doc(
A Universal Robots arm (model "UR3", "UR5", "UR10", "UR3e", "UR5e", "UR10e", "UR16e") with
the standard DH table UR publishes, the controller's joint speed limits, and analytic IK.

Base: the UR base frame (the URDF models' base_link is this frame turned by pi about z:
T_base_link = Rz(pi) T_base). Flange: DH frame 6, the URDF's "tool0"; `tool` (4x4) maps
the flange to the TCP. Joint limits default to +-2 pi; `joint_limits` is (6, 2). `base`
places the arm in the world.
)doc")
      .def(py::init(&make), py::arg("model") = "UR5", py::arg("tool") = py::none(),
           py::arg("joint_limits") = py::none(), py::kw_only(), py::arg("base") = py::none())
      .def_property_readonly(
          "model", [](const UniversalRobot& r) { return std::string(robot::ur_name(r.model())); }, "UR5, UR10e, ...")
      .def("__repr__",
           [](const UniversalRobot& r) {
             const bool tool = !r.tool().isApprox(Eigen::Isometry3d::Identity());
             return str(robot::ur_name(r.model()), "(dof=6", tool ? ", tool=set" : "", ")");
           })
      .def_property_readonly(
          "dh",
          [](const UniversalRobot& r) {
            py::array_t<double> a({6, 4});
            double* o = a.mutable_data();
            int i = 0;
            for (const auto& row : r.dh())
              o[4 * i] = row.a, o[4 * i + 1] = row.alpha, o[4 * i + 2] = row.d, o[4 * i + 3] = row.theta, ++i;
            return a;
          },
          "The standard DH table (6, 4), rows [a, alpha, d, theta] per joint (the from_dh layout).")
      .def(
          "ik",
          [](const UniversalRobot& r, const ArrayLike& T_obj, const Number& q6_free_obj) {
            const double q6_free = as_double(q6_free_obj, "q6_free");
            const auto sols = r.ik(single_pose(as_array(T_obj, "T"), "ik"), q6_free);
            py::array_t<double> out({static_cast<py::ssize_t>(sols.size()), py::ssize_t(6)});
            for (std::size_t k = 0; k < sols.size(); ++k) Eigen::Map<Vector6d>(out.mutable_data() + 6 * k) = sols[k];
            return out;
          },
          py::arg("T"), py::kw_only(), py::arg("q6_free") = 0.0, R"doc(
All analytic IK solutions (k, 6), k <= 8, within the joint limits, each checked by FK.
At the wrist singularity (sin q5 = 0) q6 is free and set to q6_free reduced to (-pi, pi]
by whole turns. T[:3, :3] must be a rotation (rvc.InvalidInputError otherwise). Raises
rvc.UnreachablePoseError saying how far outside the workspace the pose is.
)doc")
      .def(
          "ik_batch",
          [](const UniversalRobot& r, const ArrayLike& T_obj) {
            const DoubleArray T = as_array(T_obj, "T");
            const py::ssize_t n = poses(T, "T").first;
            py::array_t<double> out({n, py::ssize_t(8), py::ssize_t(6)});
            py::array_t<int> count(n);
            double* o = out.mutable_data();
            int* c = count.mutable_data();
            std::vector<Eigen::Isometry3d> P(n);
            for (py::ssize_t i = 0; i < n; ++i) P[i] = pose_at(T, i);
            {
              py::gil_scoped_release release;
              std::fill(o, o + 48 * n, std::numeric_limits<double>::quiet_NaN());
              for (py::ssize_t i = 0; i < n; ++i) {
                try {
                  Vector6d sols[8];
                  c[i] = r.ik(P[i], 0.0, sols);
                  for (int k = 0; k < c[i]; ++k) Eigen::Map<Vector6d>(o + 48 * i + 6 * k) = sols[k];
                } catch (const rvc::Unreachable&) {
                  c[i] = 0;
                }
              }
            }
            return IkBatch{out, count};
          },
          py::arg("T"),
          "Analytic IK of (N, 4, 4) poses: solutions (N, 8, 6) padded with NaN and counts (N,); an unreachable pose "
          "has count 0, a pose whose rotation block is not a rotation raises rvc.InvalidInputError for the batch.")
      .def(
          "ik_nearest",
          [](const UniversalRobot& r, const ArrayLike& T_obj, const ArrayLike& q_ref) {
            const Eigen::Isometry3d P = single_pose(as_array(T_obj, "T"), "ik_nearest");
            return Vector6d(r.ik_nearest(P, vec6(as_array(q_ref, "q_ref"), "q_ref")));
          },
          py::arg("T"), py::arg("q_ref"),
          "The analytic solution nearest q_ref (joints shifted by 2 pi k within limits).");

  m.def(
      "ur_models",
      [] {
        std::vector<std::string> names;
        for (const robot::UrModel x : robot::ur_models()) names.push_back(robot::ur_name(x));
        return names;
      },
      "The UR models with DH tables and analytic IK.");
}

}  // namespace rvc::bindings

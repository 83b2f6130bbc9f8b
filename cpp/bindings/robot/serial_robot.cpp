// Bindings of rvc/robot/serial_robot.hpp: any serial chain, from a DH table or a URDF file.
#include "rvc/robot/serial_robot.hpp"

#include "rvc/robot/franka_panda.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <variant>

#include "robot.hpp"

namespace rvc::bindings {

using robot::IkNumericOptions;
using robot::IkNumericResult;
using robot::JointType;
using robot::SerialRobot;

namespace {

constexpr char kConventions[] = "'standard', 'modified'";

struct IkNumericBatch {
  py::array_t<double> q, position_error, rotation_error;
  py::array_t<bool> success;
  py::array_t<int> attempts;
};

struct JointAxes {
  py::array_t<double> points, directions;
};

IkNumericOptions options(const Integer& restarts, const Integer& seed, const Number& tolerance,
                         const Integer& candidates) {
  IkNumericOptions o;
  o.restarts = static_cast<int>(as_int(restarts, "restarts", 0, 100000));
  o.seed = static_cast<unsigned>(as_int(seed, "seed", 0, 4294967295LL));
  o.tolerance = as_double(tolerance, "tolerance");
  o.candidates = static_cast<int>(as_int(candidates, "candidates", 1, 1000));
  return o;
}

std::vector<JointType> joint_types(const std::optional<Text>& types_obj, py::ssize_t n) {
  std::vector<JointType> out(n, JointType::Revolute);
  if (!types_obj || types_obj->h.is_none()) return out;
  const std::optional<std::string> types = as_string(*types_obj, "joint_types");
  if (static_cast<py::ssize_t>(types->size()) != n)
    throw InvalidInput(str("joint_types='", *types, "' has ", types->size(), " letters; the table has ", n, " rows"));
  for (py::ssize_t i = 0; i < n; ++i) {
    const char c = (*types)[i];
    if (c == 'P' || c == 'p') {
      out[i] = JointType::Prismatic;
    } else if (c != 'R' && c != 'r') {
      throw InvalidInput(str("joint_types='", *types, "': letter ", i, " is '", c, "', not R or P"));
    }
  }
  return out;
}

SerialRobot from_dh(const ArrayLike& table_obj, const Choice<kConventions>& convention,
                    const std::optional<Text>& types, const std::optional<ArrayLike>& limits,
                    const std::optional<ArrayLike>& velocity, const py::object& names_obj,
                    const std::optional<ArrayLike>& base, const std::optional<ArrayLike>& tool, const Text& name_obj) {
  const std::string name = as_string(name_obj, "name");
  std::vector<std::string> names;
  if (!names_obj.is_none()) {
    if (PyUnicode_Check(names_obj.ptr()) || !py::isinstance<py::sequence>(names_obj))
      throw InvalidInput("joint_names must be a sequence of str, one per row");
    for (const py::handle h : py::reinterpret_borrow<py::sequence>(names_obj))
      names.push_back(as_string(h, "joint_names[i]"));
  }
  const py::array raw = as_numeric(table_obj, "table");
  if (raw.ndim() != 2 || raw.shape(1) != 4)
    throw InvalidInput(
        str("table must have shape (n, 4), one row [a, alpha, d, theta] per joint, got ", shape_of(raw)));
  const DoubleArray t = ensured<DoubleArray>(raw, "table");
  const py::ssize_t n = t.shape(0);
  robot::DhConvention conv;
  if (convention.value == "standard") {
    conv = robot::DhConvention::Standard;
  } else if (convention.value == "modified") {
    conv = robot::DhConvention::Modified;
  } else {
    throw InvalidInput(str("convention='", convention.value, "' must be 'standard' or 'modified'"));
  }
  const std::vector<JointType> kinds = joint_types(types, n);
  std::vector<robot::DhRow> rows(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const double* r = t.data() + 4 * i;
    rows[i] = {r[0], r[1], r[2], r[3], kinds[i]};
  }
  std::vector<double> lo, hi, v;
  if (const auto l = as_limits(limits, n)) {
    lo.assign(l->first.data(), l->first.data() + n);
    hi.assign(l->second.data(), l->second.data() + n);
  }
  if (velocity && !velocity->h.is_none()) {
    const Eigen::VectorXd vv = as_vector(*velocity, n, "velocity_limits");
    v.assign(vv.data(), vv.data() + n);
  }
  return SerialRobot::from_dh(rows, conv, lo, hi, v, names, one_pose(base, "base"), one_pose(tool, "tool"), name);
}

py::array_t<double> limits_array(const SerialRobot& r) {
  py::array_t<double> a({static_cast<py::ssize_t>(r.dof()), py::ssize_t(2)});
  for (int i = 0; i < r.dof(); ++i)
    a.mutable_data()[2 * i] = r.joints()[i].lower, a.mutable_data()[2 * i + 1] = r.joints()[i].upper;
  return a;
}

}  // namespace

void bind_serial_robot(py::module_& m) {
  py::class_<IkNumericResult>(m, "IkNumericResult", "A numeric IK solution and how well it reproduces the pose.")
      .def_readonly("q", &IkNumericResult::q, "(dof,) joint values.")
      .def_readonly("success", &IkNumericResult::success,
                    "q is within the limits and reproduces the pose to the tolerance.")
      .def_readonly("attempts", &IkNumericResult::attempts, "Solver runs made (the seed, then restarts).")
      .def_readonly("position_error", &IkNumericResult::position_error, "Distance to the target (m).")
      .def_readonly("rotation_error", &IkNumericResult::rotation_error, "Angle to the target (rad).")
      .def("__repr__", [](const IkNumericResult& r) {
        return str("IkNumericResult(success=", r.success ? "True" : "False", ", attempts=", r.attempts,
                   ", position_error=", r.position_error, ", rotation_error=", r.rotation_error, ")");
      });

  py::class_<IkNumericBatch>(m, "IkNumericBatch", "Numeric IK of N poses, one row per pose.")
      .def_readonly("q", &IkNumericBatch::q, "(N, dof) joint values (the best attempt where success is False).")
      .def_readonly("success", &IkNumericBatch::success, "(N,) within the limits and within the tolerance.")
      .def_readonly("attempts", &IkNumericBatch::attempts, "(N,) solver runs made.")
      .def_readonly("position_error", &IkNumericBatch::position_error, "(N,) distance to the target (m).")
      .def_readonly("rotation_error", &IkNumericBatch::rotation_error, "(N,) angle to the target (rad).")
      .def("__repr__", [](const IkNumericBatch& b) {
        int ok = 0;
        for (py::ssize_t i = 0; i < b.success.size(); ++i) ok += b.success.data()[i];
        return str("IkNumericBatch(poses=", b.success.size(), ", solved=", ok, ")");
      });

  py::class_<JointAxes>(m, "JointAxes", "Each joint's axis in the world frame: a point on it and its direction.")
      .def_readonly("points", &JointAxes::points, "(dof, 3) a point on each axis.")
      .def_readonly("directions", &JointAxes::directions, "(dof, 3) unit direction of each axis.")
      .def("__repr__", [](const JointAxes& a) { return str("JointAxes(dof=", a.points.shape(0), ")"); });

  py::class_<robot::Joint>(m, "Joint", R"doc(
One joint and the link it moves, in the parent link's frame: child = parent M(q) tip, where
M(q) turns by q about (revolute) or slides by q along (prismatic) the line through `point`
with direction `axis`.
)doc")
      .def_readonly("name", &robot::Joint::name)
      .def_readonly("link", &robot::Joint::link, "The name of the link it moves.")
      .def_property_readonly(
          "type", [](const robot::Joint& j) { return j.type == JointType::Prismatic ? "P" : "R"; }, "R or P.")
      .def_property_readonly(
          "point", [](const robot::Joint& j) { return Eigen::Vector3d(j.point); }, "(3,) a point on the axis.")
      .def_property_readonly(
          "axis", [](const robot::Joint& j) { return Eigen::Vector3d(j.axis); }, "(3,) unit direction.")
      .def_property_readonly(
          "tip", [](const robot::Joint& j) { return pose_array(j.tip); }, "(4, 4) the child's frame at q = 0.")
      .def_readonly("lower", &robot::Joint::lower)
      .def_readonly("upper", &robot::Joint::upper)
      .def_readonly("velocity", &robot::Joint::velocity, "Velocity limit (inf if unknown).")
      .def("__repr__", [](const robot::Joint& j) {
        return str("Joint('", j.name, "', ", j.type == JointType::Prismatic ? "P" : "R", ", link='", j.link, "')");
      });

  py::class_<SerialRobot>(m, "SerialRobot", R"doc(
A serial chain of revolute and prismatic joints with limits, a base and a tool.

Build one with SerialRobot.from_dh(table) or SerialRobot.from_urdf(path); the UR presets
(rvc.robot.UR5 ...) are SerialRobots with analytic IK. Frames: `base` (4x4) places the
chain's root link in the world; fk, fk_all, the Jacobian and IK targets are all in that
world frame (the robot's base frame when base is the identity). `tool` (4x4) maps the last
link (the flange) to the TCP. Angles in rad, lengths in m. An object keeps no mutable state:
one may be shared between threads.
)doc")
      .def_static("from_dh", &from_dh, py::arg("table"), py::arg("convention") = "standard", py::kw_only(),
                  py::arg("joint_types") = py::none(), py::arg("joint_limits") = py::none(),
                  py::arg("velocity_limits") = py::none(), py::arg("joint_names") = py::none(),
                  py::arg("base") = py::none(), py::arg("tool") = py::none(), py::arg("name") = "", R"doc(
A robot from a DH table (n, 4), one row [a, alpha, d, theta] per joint.

convention="standard": T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) (Siciliano et al. 2.8.2; the joint
moves about z of frame i-1). convention="modified" (Craig): T_i = Rx(alpha_{i-1})
Tx(a_{i-1}) Rz(theta_i) Tz(d_i) (row i holds a_{i-1}, alpha_{i-1}, d_i, theta_i; the joint
moves about z of frame i). The joint variable adds to theta (revolute) or d (prismatic), so
those columns hold offsets. joint_types: a string of R and P (default all R). joint_limits
(n, 2) default to +-2 pi for revolute joints; prismatic joints need them. velocity_limits:
a number or (n,), default inf. Link frames are the DH frames: fk_all(q)[i] is frame i.
)doc")
      .def_static(
          "from_urdf",
          [](const PathArg& path, const std::optional<Text>& base_link, const std::optional<Text>& tip_link,
             const std::optional<ArrayLike>& base, const std::optional<ArrayLike>& tool) {
            auto text = [](const std::optional<Text>& x, const char* name) {
              return x && !x->h.is_none() ? as_string(*x, name) : std::string();
            };
            return SerialRobot::from_urdf(as_path(path, "path"), text(base_link, "base_link"),
                                          text(tip_link, "tip_link"), one_pose(base, "base"), one_pose(tool, "tool"));
          },
          py::arg("path"), py::arg("base_link") = py::none(), py::arg("tip_link") = py::none(), py::kw_only(),
          py::arg("base") = py::none(), py::arg("tool") = py::none(), R"doc(
A robot from the chain of a URDF file between base_link (default: the root link) and
tip_link (default: the only leaf below base_link; if the tree branches, an error names the
leaves). Parsed with urdfdom. Fixed joints are folded into the next moving joint, and those
after the last moving joint into the last link, so the last link frame is tip_link's.
Revolute and prismatic joints keep the file's position and velocity limits; continuous
joints have infinite position limits. The root link's frame is the robot's base frame.
Mimic tags are ignored (each joint is independent). Raises rvc.InvalidInputError for a
missing file, a file that is not a URDF, a link that does not exist, a tip not below the
base, a branch without a tip, or a floating or planar joint.
)doc")
      .def_property_readonly("dof", &SerialRobot::dof, "Number of joints.")
      .def_property_readonly("joints", &SerialRobot::joints, "The chain: one Joint per joint, base to tip.")
      .def_property_readonly("name", &SerialRobot::name, "The model's name (the URDF robot name, UR5, ...).")
      .def_property_readonly(
          "joint_names",
          [](const SerialRobot& r) {
            std::vector<std::string> v;
            for (const auto& j : r.joints()) v.push_back(j.name);
            return v;
          },
          "One name per joint.")
      .def_property_readonly(
          "link_names",
          [](const SerialRobot& r) {
            std::vector<std::string> v{r.root_link()};
            for (const auto& j : r.joints()) v.push_back(j.link);
            return v;
          },
          "The root link, then the link each joint moves (dof + 1 names, the frames of fk_all).")
      .def_property_readonly(
          "joint_types",
          [](const SerialRobot& r) {
            std::string s;
            for (const auto& j : r.joints()) s += j.type == JointType::Prismatic ? 'P' : 'R';
            return s;
          },
          "One letter per joint: R (revolute) or P (prismatic).")
      .def_property_readonly("joint_limits", &limits_array,
                             "(dof, 2): [lower, upper] per joint (rad or m; +-inf for continuous joints).")
      .def_property_readonly(
          "velocity_limits", [](const SerialRobot& r) { return Eigen::VectorXd(r.velocity_limits()); },
          "(dof,) maximum joint speeds (rad/s or m/s; inf where the model gives none).")
      .def_property_readonly(
          "base", [](const SerialRobot& r) { return pose_array(r.base()); }, "(4, 4) the root link in the world.")
      .def_property_readonly(
          "tool", [](const SerialRobot& r) { return pose_array(r.tool()); }, "(4, 4) the TCP in the last link's frame.")
      .def("__repr__",
           [](const SerialRobot& r) {
             std::string types;
             for (const auto& j : r.joints()) types += j.type == JointType::Prismatic ? 'P' : 'R';
             return str("SerialRobot(name='", r.name(), "', dof=", r.dof(), ", joints=", types, ")");
           })
      .def(
          "fk",
          [](const SerialRobot& r, const ArrayLike& q_obj) {
            const DoubleArray q = as_array(q_obj, "q");
            const auto [n, batch] = configurations(q, r.dof(), "q");
            py::array_t<double> out =
                batch ? py::array_t<double>({n, py::ssize_t(4), py::ssize_t(4)}) : py::array_t<double>({4, 4});
            for (py::ssize_t i = 0; i < n; ++i) r.require_q(row(q, i, r.dof()), "q");
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) put_pose(r.fk(row(q, i, r.dof())), o + 16 * i);
            }
            return out;
          },
          py::arg("q"), "TCP pose(s) in the world frame: (dof,) -> (4, 4), (N, dof) -> (N, 4, 4).")
      .def(
          "fk_all",
          [](const SerialRobot& r, const ArrayLike& q_obj) {
            const DoubleArray q = as_array(q_obj, "q");
            const auto [n, batch] = configurations(q, r.dof(), "q");
            const py::ssize_t k = r.dof() + 1;
            py::array_t<double> out = batch ? py::array_t<double>({n, k, py::ssize_t(4), py::ssize_t(4)})
                                            : py::array_t<double>({k, py::ssize_t(4), py::ssize_t(4)});
            for (py::ssize_t i = 0; i < n; ++i) r.require_q(row(q, i, r.dof()), "q");
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              std::vector<Eigen::Isometry3d> frames(k);
              for (py::ssize_t i = 0; i < n; ++i) {
                r.fk_all(row(q, i, r.dof()), frames.data());
                for (py::ssize_t f = 0; f < k; ++f) put_pose(frames[f], o + 16 * (k * i + f));
              }
            }
            return out;
          },
          py::arg("q"), R"doc(
Every link frame in the world frame: (dof,) -> (dof + 1, 4, 4), (N, dof) -> (N, dof + 1, 4, 4).
Frame 0 is the base, frame i the link joint i moves (link_names[i]); the TCP is fk(q).
)doc")
      .def(
          "fk_kdl",
          [](const SerialRobot& r, const ArrayLike& q_obj) {
            const DoubleArray q = as_array(q_obj, "q");
            if (configurations(q, r.dof(), "q").second) throw InvalidInput("fk_kdl takes one configuration (dof,)");
            return pose_array(r.fk_kdl(row(q, 0, r.dof())));
          },
          py::arg("q"), "The TCP pose through KDL's ChainFkSolverPos_recursive (a reference).")
      .def(
          "jacobian",
          [](const SerialRobot& r, const ArrayLike& q_obj) {
            const DoubleArray q = as_array(q_obj, "q");
            const auto [n, batch] = configurations(q, r.dof(), "q");
            const py::ssize_t d = r.dof();
            py::array_t<double> out =
                batch ? py::array_t<double>({n, py::ssize_t(6), d}) : py::array_t<double>({py::ssize_t(6), d});
            for (py::ssize_t i = 0; i < n; ++i) r.require_q(row(q, i, r.dof()), "q");
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>> J(o + 6 * d * i, 6, d);
                J = r.jacobian(row(q, i, r.dof()));
              }
            }
            return out;
          },
          py::arg("q"), R"doc(
The geometric Jacobian (6, dof), or (N, 6, dof) for (N, dof): rows [v; w], linear rows
first, with v the velocity of the TCP origin (the reference point) and w the angular
velocity, both expressed in the world frame of fk (the base frame when base is the
identity): [v; w] = J(q) qd. A revolute joint's column is [z x (p_tcp - p), z], a prismatic
one's [z, 0], for its axis z through p.
)doc")
      .def(
          "manipulability",
          [](const SerialRobot& r, const ArrayLike& q_obj) -> std::variant<double, py::array_t<double>> {
            const DoubleArray q = as_array(q_obj, "q");
            const auto [n, batch] = configurations(q, r.dof(), "q");
            if (!batch) return r.manipulability(row(q, 0, r.dof()));
            py::array_t<double> out(n);
            for (py::ssize_t i = 0; i < n; ++i) r.require_q(row(q, i, r.dof()), "q");
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) o[i] = r.manipulability(row(q, i, r.dof()));
            }
            return out;
          },
          py::arg("q"), "Yoshikawa's manipulability sqrt(det(J J^T)) (of J^T J below 6 joints); (N,) for (N, dof).")
      .def(
          "joint_axes",
          [](const SerialRobot& r, const ArrayLike& q_obj) {
            const DoubleArray q = as_array(q_obj, "q");
            if (configurations(q, r.dof(), "q").second) throw InvalidInput("joint_axes takes one configuration (dof,)");
            Eigen::MatrixX3d p(r.dof(), 3), d(r.dof(), 3);
            r.joint_axes(row(q, 0, r.dof()), p, d);
            JointAxes out{py::array_t<double>({r.dof(), 3}), py::array_t<double>({r.dof(), 3})};
            Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(out.points.mutable_data(), r.dof(),
                                                                                  3) = p;
            Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(out.directions.mutable_data(),
                                                                                  r.dof(), 3) = d;
            return out;
          },
          py::arg("q"), "Each joint's axis in the world frame at q: points (dof, 3) and unit directions (dof, 3).")
      .def(
          "ik_numeric",
          [](const SerialRobot& r, const ArrayLike& T_obj, const ArrayLike& seed_obj, const Integer& restarts,
             const Integer& seed, const Number& tolerance, const Integer& candidates) {
            const DoubleArray T = as_array(T_obj, "T"), q = as_array(seed_obj, "q_seed");
            if (poses(T, "T").second) throw InvalidInput("ik_numeric takes one pose (4, 4); use ik_numeric_batch");
            if (configurations(q, r.dof(), "q_seed").second) throw InvalidInput("ik_numeric takes one seed (dof,)");
            const IkNumericOptions o = options(restarts, seed, tolerance, candidates);
            const Eigen::Isometry3d P = pose_at(T, 0);
            const Eigen::VectorXd s = row(q, 0, r.dof());
            IkNumericResult res;
            {
              py::gil_scoped_release release;
              res = r.ik_numeric(P, s, o);
            }
            return res;
          },
          py::arg("T"), py::arg("q_seed"), py::kw_only(), py::arg("restarts") = 50, py::arg("seed") = 0,
          py::arg("tolerance") = 1e-9, py::arg("candidates") = 1, R"doc(
Numeric IK for any number of joints: KDL's ChainIkSolverPos_LMA from q_seed, then from
`restarts` seeded random configurations within the joint limits, each polished by Newton
steps (least norm for redundant arms). A solution is within the limits (revolute joints
moved by whole turns nearest the seed) and reproduces T to `tolerance` (m and rad); of the
first `candidates` solutions the one nearest q_seed is returned. The result gives q,
success, attempts and the remaining errors (the best attempt within the limits when none
succeeds). T[:3, :3] must be a rotation (rvc.InvalidInputError otherwise).
)doc")
      .def(
          "ik_numeric_batch",
          [](const SerialRobot& r, const ArrayLike& T_obj, const ArrayLike& seed_obj, const Integer& restarts,
             const Integer& seed, const Number& tolerance, const Integer& candidates) {
            const DoubleArray T = as_array(T_obj, "T"), q = as_array(seed_obj, "q_seed");
            const auto [n, batch] = poses(T, "T");
            (void)batch;
            const auto [ns, seeds] = configurations(q, r.dof(), "q_seed");
            if (seeds && ns != n) throw InvalidInput(str("q_seed has ", ns, " rows for ", n, " poses"));
            const IkNumericOptions o = options(restarts, seed, tolerance, candidates);
            std::vector<Eigen::Isometry3d> P(n);
            for (py::ssize_t i = 0; i < n; ++i) P[i] = pose_at(T, i);
            for (py::ssize_t i = 0; i < ns; ++i) r.require_q(row(q, i, r.dof()), "q_seed");
            const py::ssize_t d = r.dof();
            IkNumericBatch out{py::array_t<double>({n, d}), py::array_t<double>(n), py::array_t<double>(n),
                               py::array_t<bool>(n), py::array_t<int>(n)};
            double *qo = out.q.mutable_data(), *pe = out.position_error.mutable_data(),
                   *re = out.rotation_error.mutable_data();
            bool* ok = out.success.mutable_data();
            int* at = out.attempts.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                const IkNumericResult res = r.ik_numeric(P[i], row(q, seeds ? i : 0, r.dof()), o);
                Eigen::Map<Eigen::VectorXd>(qo + d * i, d) = res.q;
                pe[i] = res.position_error, re[i] = res.rotation_error, ok[i] = res.success, at[i] = res.attempts;
              }
            }
            return out;
          },
          py::arg("T"), py::arg("q_seed"), py::kw_only(), py::arg("restarts") = 50, py::arg("seed") = 0,
          py::arg("tolerance") = 1e-9, py::arg("candidates") = 1,
          "ik_numeric of (N, 4, 4) poses from one seed (dof,) or one per pose (N, dof); rows of arrays.")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return py::module_::import("rvc.robot.plot").attr("plot_robot")(self, *args, **kwargs);
          },
          R"doc(
plot(q, *, ax=None, color=None, frames=True, axes=True, label=None): draws the robot at q in
a matplotlib 3-D axes (links as lines between the joint axes' feet and the frame origins,
each joint axis as a short segment, the base and tool frames as RGB triads) and returns the
axes (rvc.robot.plot.plot_robot).
)doc")
      .def(
          "animate",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return py::module_::import("rvc.robot.plot").attr("animate_robot")(self, *args, **kwargs);
          },
          R"doc(
animate(times, Q, path, *, fps=20, dpi=80, trail=True): writes the robot following the
joint samples Q (N, dof) at `times` to a GIF (or MP4 where ffmpeg is available) at `path`
and returns the path (rvc.robot.plot.animate_robot).
)doc");

  m.def(
      "franka_panda",
      [](const std::optional<ArrayLike>& tool, const std::optional<ArrayLike>& base) {
        return robot::franka_panda(one_pose(tool, "tool"), one_pose(base, "base"));
      },
      py::kw_only(), py::arg("tool") = py::none(), py::arg("base") = py::none(), R"doc(
The Franka Emika Panda (7 revolute joints) from the modified DH table, joint limits and
speeds Franka publishes. Frame 0 is the URDF's panda_link0; the last link frame is the
flange (panda_link8, 0.107 m beyond DH frame 7); `tool` maps it to the TCP. IK: ik_numeric.
)doc");
}

}  // namespace rvc::bindings

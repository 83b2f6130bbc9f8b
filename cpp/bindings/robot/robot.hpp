// Conversions shared by the robot bindings: joint vectors, poses, batches.
#pragma once

#include <optional>
#include <utility>

#include "../common/convert.hpp"
#include "rvc/robot/serial_robot.hpp"

namespace rvc::bindings {

/// (dof,) -> one configuration, (N, dof) -> N; returns N and whether the input was a batch.
inline std::pair<py::ssize_t, bool> configurations(const DoubleArray& q, int dof, const char* name) {
  if (q.ndim() == 1 && q.shape(0) == dof) return {1, false};
  if (q.ndim() == 2 && q.shape(1) == dof) return {q.shape(0), true};
  throw InvalidInput(
      str(name, " must have shape (", dof, ",) or (N, ", dof, ") for this ", dof, "-joint robot, got ", shape_of(q)));
}

/// (4, 4) -> one pose, (N, 4, 4) -> N.
inline std::pair<py::ssize_t, bool> poses(const DoubleArray& T, const char* name) {
  if (T.ndim() == 2 && T.shape(0) == 4 && T.shape(1) == 4) return {1, false};
  if (T.ndim() == 3 && T.shape(1) == 4 && T.shape(2) == 4) return {T.shape(0), true};
  throw InvalidInput(str(name, " must have shape (4, 4) or (N, 4, 4), got ", shape_of(T)));
}

/// Pose i of a (4, 4) or (N, 4, 4) array; its last row must be [0 0 0 1].
inline Eigen::Isometry3d pose_at(const DoubleArray& T, py::ssize_t i, const char* name = "T") {
  Eigen::Isometry3d P;
  P.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(T.data() + 16 * i);
  const Eigen::RowVector4d last = P.matrix().row(3);
  if (!(last - Eigen::RowVector4d(0, 0, 0, 1)).isZero(1e-12))
    throw InvalidInput(str("the last row of ", name, " must be [0 0 0 1]"));
  return P;
}

/// One pose argument (4, 4), or the identity for None.
inline Eigen::Isometry3d one_pose(const std::optional<ArrayLike>& x, const char* name) {
  if (!x || x->h.is_none()) return Eigen::Isometry3d::Identity();
  const DoubleArray a = as_array(*x, name);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw InvalidInput(str(name, " must have shape (4, 4), got ", shape_of(a)));
  return pose_at(a, 0, name);
}

inline void put_pose(const Eigen::Isometry3d& P, double* out) {
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> M(out);
  M = P.matrix();
}

inline py::array_t<double> pose_array(const Eigen::Isometry3d& P) {
  py::array_t<double> a({4, 4});
  put_pose(P, a.mutable_data());
  return a;
}

/// Configuration i of a (dof,) or (N, dof) array.
inline Eigen::Map<const Eigen::VectorXd> row(const DoubleArray& q, py::ssize_t i, int dof) {
  return Eigen::Map<const Eigen::VectorXd>(q.data() + dof * i, dof);
}

/// Joint limits (dof, 2) as [lower, upper] columns, or std::nullopt for None.
inline std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>> as_limits(const std::optional<ArrayLike>& x,
                                                                            py::ssize_t dof) {
  if (!x || x->h.is_none()) return std::nullopt;
  const DoubleArray a = as_array(*x, "joint_limits");
  if (a.ndim() != 2 || a.shape(0) != dof || a.shape(1) != 2)
    throw InvalidInput(str("joint_limits must have shape (", dof, ", 2): [lower, upper] per joint, got ", shape_of(a)));
  Eigen::VectorXd lo(dof), hi(dof);
  for (py::ssize_t i = 0; i < dof; ++i) {
    lo[i] = a.data()[2 * i], hi[i] = a.data()[2 * i + 1];
    if (std::isnan(lo[i]) || std::isnan(hi[i]) || !(lo[i] < hi[i]))
      throw InvalidInput(str("joint_limits[", i, "] = [", lo[i], ", ", hi[i], "]: lower < upper is required"));
  }
  return std::make_pair(lo, hi);
}

void bind_serial_robot(py::module_& m);
void bind_universal_robot(py::module_& m);

}  // namespace rvc::bindings

// Bindings of rvc/camera/pose.hpp: camera pose from 2D-3D correspondences (Fiore, Levenberg-Marquardt, RANSAC),
// projection, similarity.
#include "rvc/camera/pose.hpp"

#include <pybind11/stl.h>

#include "camera.hpp"

namespace rvc::bindings {

namespace {
constexpr char kSolvers[] = "'fiore'";
}  // namespace

Eigen::Matrix3d rotation_of(const Eigen::Matrix3d& R) {
  if (!R.allFinite()) throw InvalidInput("R is not finite");
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (orth > 1e-6 || R.determinant() < 0)
    throw InvalidInput(str("R is not a rotation: |R^T R - I|=", orth, " (limit 1e-6), det R=", R.determinant()));
  return R;
}

camera::Pose pose_of(py::handle h) {
  if (py::isinstance<camera::Pose>(h)) return h.cast<camera::Pose>();
  camera::Pose p;
  if (py::isinstance<py::tuple>(h) || py::isinstance<py::list>(h)) {
    const py::sequence s = h.cast<py::sequence>();
    if (s.size() != 2) throw InvalidInput(str("a pose as a sequence must be (R, t), got ", s.size(), " items"));
    const py::array R = as_numeric(s[0], "R"), t = as_numeric(s[1], "t");
    if (R.ndim() != 2 || R.shape(0) != 3 || R.shape(1) != 3)
      throw InvalidInput(str("R must be 3 x 3, got shape ", shape_of(R)));
    if (t.size() != 3) throw InvalidInput(str("t must have 3 values, got shape ", shape_of(t)));
    const DoubleArray Rm = ensured<DoubleArray>(R);
    p.R = rotation_of(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(Rm.data()));
    const auto tv = ensured<py::array_t<double, py::array::c_style | py::array::forcecast>>(t);
    p.t = Eigen::Vector3d(tv.data()[0], tv.data()[1], tv.data()[2]);
  } else {
    const py::array a = as_numeric(h, "pose");
    if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
      throw InvalidInput(str("pose must be a Pose, (R, t) or a 4 x 4 matrix, got shape ", shape_of(a)));
    const Eigen::Matrix4d T = a.cast<Eigen::Matrix4d>();
    if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
      throw InvalidInput(str("a 4 x 4 pose must end with the row [0, 0, 0, 1], got [", T(3, 0), ", ", T(3, 1), ", ",
                             T(3, 2), ", ", T(3, 3), "]"));
    p.R = rotation_of(T.topLeftCorner<3, 3>());
    p.t = T.topRightCorner<3, 1>();
  }
  if (!p.t.allFinite()) throw InvalidInput("t is not finite");
  return p;
}

void bind_pose(py::module_& m) {
  py::class_<camera::Pose>(m, "Pose",
                           "World-to-camera pose: x_cam = R x_world + t (OpenCV axes: x right, y down, z forward).")
      .def(py::init([](const ArrayLike& R, const ArrayLike& t) { return pose_of(py::make_tuple(R.h, t.h)); }),
           py::arg("R"), py::arg("t"))
      .def_static(
          "from_matrix", [](const ArrayLike& T) { return pose_of(T.h); }, py::arg("T"),
          "From a 4 x 4 world-to-camera matrix (rvc.geometry.look_at gives one), a Pose or (R, t).")
      .def_property_readonly(
          "R", [](const camera::Pose& p) { return Eigen::Matrix3d(p.R); }, "(3, 3) rotation.")
      .def_property_readonly(
          "t", [](const camera::Pose& p) { return Eigen::Vector3d(p.t); }, "(3,) translation.")
      .def_property_readonly(
          "center", [](const camera::Pose& p) { return Eigen::Vector3d(-p.R.transpose() * p.t); },
          "(3,) camera centre in the world, -R^T t.")
      .def_property_readonly(
          "matrix",
          [](const camera::Pose& p) {
            Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
            T.topLeftCorner<3, 3>() = p.R;
            T.topRightCorner<3, 1>() = p.t;
            return T;
          },
          "(4, 4) world-to-camera homogeneous matrix.")
      .def(
          "inverse",
          [](const camera::Pose& p) {
            camera::Pose q;
            q.R = p.R.transpose();
            q.t = -(q.R * p.t);
            return q;
          },
          "The camera-to-world pose.")
      .def(py::pickle([](const camera::Pose& p) { return py::make_tuple(Eigen::Matrix3d(p.R), Eigen::Vector3d(p.t)); },
                      [](const py::tuple& t) { return pose_of(t); }))
      .def("__repr__", [](const camera::Pose& p) {
        const Eigen::AngleAxisd aa(p.R);
        return str("Pose(angle=", aa.angle() * 180.0 / M_PI, " deg about [", aa.axis()[0], ", ", aa.axis()[1], ", ",
                   aa.axis()[2], "], t=[", p.t[0], ", ", p.t[1], ", ", p.t[2], "])");
      });

  m.def(
      "pnp_fiore",
      [](const ArrayLike& p3, const ArrayLike& p2, const IntrinsicsLike& K_obj, const Number& planar_tolerance_obj) {
        const double planar_tolerance = as_double(planar_tolerance_obj, "planar_tolerance");
        const camera::Intrinsics K = intrinsics_of(K_obj);
        const auto [X, x] = correspondences(p3, p2);
        py::gil_scoped_release release;
        return camera::pnp_fiore(X.data(), x.data(), static_cast<std::size_t>(X.shape(0)), K, planar_tolerance);
      },
      py::arg("points3d"), py::arg("points2d"), py::arg("K"), py::kw_only(), py::arg("planar_tolerance") = 1e-9,
      R"(Camera pose by Fiore's linear exterior orientation (TPAMI 2001), in O(n).

points3d (N, 3) model points, points2d (N, 2) pixels, K an Intrinsics or 3 x 3 matrix.
N >= 6, or N >= 4 when the model points are coplanar (smallest principal spread at most
planar_tolerance times the largest). Raises InvalidInputError for too few, collinear or
non-finite points.)");

  m.def(
      "coplanar",
      [](const ArrayLike& p3, const Number& tolerance_obj) {
        const double tolerance = as_double(tolerance_obj, "tolerance");
        const DoubleArray X = as_rows(p3, "points3d", 3);
        for (py::ssize_t i = 0; i < X.size(); ++i)
          if (!std::isfinite(X.data()[i])) throw InvalidInput(str("points3d row ", i / 3, " is not finite"));
        return camera::coplanar(X.data(), static_cast<std::size_t>(X.shape(0)), tolerance);
      },
      py::arg("points3d"), py::kw_only(), py::arg("tolerance") = 1e-9,
      "Whether the smallest principal spread of the points is at most tolerance times the largest.");

  py::class_<camera::Similarity>(m, "Similarity", "dst = scale R src + t.")
      .def_property_readonly("R", [](const camera::Similarity& s) { return Eigen::Matrix3d(s.R); })
      .def_property_readonly("t", [](const camera::Similarity& s) { return Eigen::Vector3d(s.t); })
      .def_readonly("scale", &camera::Similarity::scale)
      .def(
          "apply",
          [](const camera::Similarity& s, const ArrayLike& pts) {
            const DoubleArray P = as_rows(pts, "points", 3);
            py::array_t<double> out = new_rows(P.shape(0), 3);
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < P.shape(0); ++i)
              Eigen::Vector3d::Map(o + 3 * i) = s.scale * (s.R * Eigen::Vector3d::Map(P.data() + 3 * i)) + s.t;
            return out;
          },
          py::arg("points"), "scale R p + t for each row of an (N, 3) array.")
      .def("__repr__", [](const camera::Similarity& s) {
        return str("Similarity(scale=", s.scale, ", t=[", s.t[0], ", ", s.t[1], ", ", s.t[2], "])");
      });

  m.def(
      "align_similarity",
      [](const ArrayLike& src_obj, const ArrayLike& dst_obj, bool with_scale) {
        const DoubleArray S = as_rows(src_obj, "src", 3);
        const DoubleArray D = as_rows(dst_obj, "dst", 3);
        if (S.shape(0) != D.shape(0)) throw InvalidInput(str("src has ", S.shape(0), " rows but dst has ", D.shape(0)));
        for (py::ssize_t i = 0; i < S.size(); ++i)
          if (!std::isfinite(S.data()[i]) || !std::isfinite(D.data()[i]))
            throw InvalidInput(str("row ", i / 3, " of src or dst is not finite"));
        bool spread = false;
        for (py::ssize_t i = 3; i < S.size() && !spread; ++i) spread = S.data()[i] != S.data()[i % 3];
        if (!spread) throw InvalidInput("the src points all coincide: no similarity is determined");
        return camera::umeyama(S.data(), D.data(), static_cast<std::size_t>(S.shape(0)), with_scale);
      },
      py::arg("src"), py::arg("dst"), py::kw_only(), py::arg("scale") = true,
      "Least-squares similarity (Umeyama 1991) with dst ~ scale R src + t; scale=False fixes it at 1.");

  m.def(
      "project",
      [](const ArrayLike& p3, const IntrinsicsLike& K_obj, const PoseLike& pose_obj) {
        const camera::Intrinsics K = intrinsics_of(K_obj);
        const camera::Pose pose = pose_of(pose_obj);
        const DoubleArray X = as_rows(p3, "points3d", 3);
        py::array_t<double> uv = new_rows(X.shape(0), 2);
        double* out = uv.mutable_data();
        {
          py::gil_scoped_release release;
          camera::project(X.data(), static_cast<std::size_t>(X.shape(0)), K, pose, out);
        }
        return uv;
      },
      py::arg("points3d"), py::arg("K"), py::arg("pose"),
      "Pixels (N, 2) of world points (N, 3) seen by a camera at `pose` (Pose, (R, t) or 4 x 4); NaN behind it.");

  m.def(
      "reprojection_error",
      [](const ArrayLike& p3, const ArrayLike& p2, const IntrinsicsLike& K_obj, const PoseLike& pose_obj) {
        const camera::Intrinsics K = intrinsics_of(K_obj);
        const camera::Pose pose = pose_of(pose_obj);
        const auto [X, x] = correspondences(p3, p2);
        py::array_t<double> e = new_rows(X.shape(0), 1);
        double* out = e.mutable_data();
        {
          py::gil_scoped_release release;
          camera::reprojection_errors(X.data(), x.data(), static_cast<std::size_t>(X.shape(0)), K, pose, out);
        }
        return e;
      },
      py::arg("points3d"), py::arg("points2d"), py::arg("K"), py::arg("pose"),
      "Per-correspondence reprojection error (N,) in pixels; inf for a point behind the camera.");

  py::class_<camera::Refinement>(m, "Refinement", "A pose refined by Levenberg-Marquardt.")
      .def_readonly("pose", &camera::Refinement::pose)
      .def_property_readonly("R", [](const camera::Refinement& r) { return Eigen::Matrix3d(r.pose.R); })
      .def_property_readonly("t", [](const camera::Refinement& r) { return Eigen::Vector3d(r.pose.t); })
      .def_readonly("rms_px", &camera::Refinement::rms_px)
      .def_readonly("iterations", &camera::Refinement::iterations)
      .def_readonly("converged", &camera::Refinement::converged)
      .def("__repr__", [](const camera::Refinement& r) {
        return str("Refinement(rms_px=", r.rms_px, ", iterations=", r.iterations,
                   ", converged=", r.converged ? "True" : "False", ")");
      });

  m.def(
      "refine_pose",
      [](const ArrayLike& p3, const ArrayLike& p2, const IntrinsicsLike& K_obj, const PoseLike& pose_obj,
         const Integer& max_iterations, const Number& tolerance_obj) {
        const double tolerance = as_double(tolerance_obj, "tolerance");
        const camera::Intrinsics K = intrinsics_of(K_obj);
        const camera::Pose pose = pose_of(pose_obj);
        const auto [X, x] = correspondences(p3, p2);
        camera::RefineOptions o;
        o.max_iterations = static_cast<int>(as_int(max_iterations, "max_iterations", 1, 1000000));
        o.tolerance = tolerance;
        py::gil_scoped_release release;
        return camera::refine_pose(X.data(), x.data(), static_cast<std::size_t>(X.shape(0)), K, pose, o);
      },
      py::arg("points3d"), py::arg("points2d"), py::arg("K"), py::arg("pose"), py::kw_only(),
      py::arg("max_iterations") = 100, py::arg("tolerance") = 1e-12,
      "Levenberg-Marquardt on the squared reprojection error from `pose` (N >= 3 points in front of it).");

  py::class_<camera::PnpRansacResult>(m, "PnpRansacResult", "A robust pose with its inliers.")
      .def_readonly("pose", &camera::PnpRansacResult::pose)
      .def_property_readonly("R", [](const camera::PnpRansacResult& r) { return Eigen::Matrix3d(r.pose.R); })
      .def_property_readonly("t", [](const camera::PnpRansacResult& r) { return Eigen::Vector3d(r.pose.t); })
      .def_property_readonly(
          "inliers",
          [](const camera::PnpRansacResult& r) {
            py::array_t<std::int64_t> a(static_cast<py::ssize_t>(r.inliers.size()));
            std::copy(r.inliers.begin(), r.inliers.end(), a.mutable_data());
            return a;
          },
          "Indices of the inliers, increasing.")
      .def_readonly("rms_px", &camera::PnpRansacResult::rms_px)
      .def_readonly("iterations", &camera::PnpRansacResult::iterations)
      .def("__repr__", [](const camera::PnpRansacResult& r) {
        return str("PnpRansacResult(inliers=", r.inliers.size(), ", rms_px=", r.rms_px, ", iterations=", r.iterations,
                   ")");
      });

  m.def(
      "pnp_ransac",
      [](const ArrayLike& p3, const ArrayLike& p2, const IntrinsicsLike& K_obj, const Choice<kSolvers>& solver_choice,
         const Number& threshold_px_obj, const Integer& seed, const Integer& max_iterations,
         const Number& probability_obj, const Integer& sample_size, bool refine) {
        const double threshold_px = as_double(threshold_px_obj, "threshold_px");
        const double probability = as_double(probability_obj, "probability");
        const std::string& solver = solver_choice.value;
        if (solver != "fiore") throw InvalidInput(str("solver='", solver, "' is not known; available: 'fiore'"));
        const camera::Intrinsics K = intrinsics_of(K_obj);
        const auto [X, x] = correspondences(p3, p2);
        camera::PnpRansacOptions o;
        o.threshold_px = threshold_px;
        o.seed = as_seed(seed);
        o.max_iterations = static_cast<int>(as_int(max_iterations, "max_iterations", 1, 100000000));
        o.probability = probability;
        o.sample_size = static_cast<int>(as_int(sample_size, "sample_size", 0, kMaxInt));
        o.refine = refine;
        py::gil_scoped_release release;
        return camera::pnp_ransac(X.data(), x.data(), static_cast<std::size_t>(X.shape(0)), K, o);
      },
      py::arg("points3d"), py::arg("points2d"), py::arg("K"), py::kw_only(), py::arg("solver") = "fiore",
      py::arg("threshold_px") = 2.0, py::arg("seed") = 0, py::arg("max_iterations") = 2000,
      py::arg("probability") = 0.999, py::arg("sample_size") = 0, py::arg("refine") = true,
      R"(Robust pose: RANSAC over minimal Fiore samples (6 points, 4 for a coplanar model),
MSAC scoring with threshold_px, re-estimation on the inliers, then Levenberg-Marquardt.)");
}

}  // namespace rvc::bindings

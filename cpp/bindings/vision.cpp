// Bindings of rvc::vision: numpy arrays in and out (clouds, masks, meshes), small result
// structs whose array members are views kept alive by the struct.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "arrays.hpp"
#include "buffer_pool.hpp"
#include "rvc/error.hpp"
#include "rvc/vision/boundary.hpp"
#include "rvc/vision/cloud.hpp"
#include "rvc/vision/fitting.hpp"
#include "rvc/vision/io.hpp"
#include "rvc/vision/mesh.hpp"
#include "rvc/vision/pca.hpp"

namespace py = pybind11;
namespace v = rvc::vision;
using rvc::InvalidInput;
using rvc::str;
using rvc::bindings::as_numeric;
using rvc::bindings::pooled_array;
using rvc::bindings::shape_of;

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// (N, 3) points as C-contiguous doubles (no copy for float64 input).
DoubleArray as_points(py::handle h, const char* name = "points") { return rvc::bindings::as_rows(h, name, 3); }

// An H x W mask (any numeric or bool dtype; nonzero = set) as bytes.
ByteArray as_mask(py::handle h, const char* name, py::ssize_t height = -1, py::ssize_t width = -1) {
  const py::array a = as_numeric(h, name);
  if (a.ndim() != 2) throw InvalidInput(str(name, " must be a 2-D array (H, W), got ", shape_of(a)));
  if (height >= 0 && (a.shape(0) != height || a.shape(1) != width))
    throw InvalidInput(str(name, " has shape ", shape_of(a), ", the cloud is (", height, ", ", width, ")"));
  if (a.dtype().kind() == 'b' || (a.dtype().kind() == 'u' && a.dtype().itemsize() == 1)) return ByteArray::ensure(a);
  py::array nz = a.attr("__ne__")(0);
  return ByteArray::ensure(nz);
}

// The organised cloud's xyz (H, W, 3) float32 and valid (H, W).
std::pair<FloatArray, ByteArray> as_organized(py::handle xyz_obj, py::handle valid_obj) {
  const py::array a = as_numeric(xyz_obj, "xyz");
  if (a.ndim() != 3 || a.shape(2) != 3) throw InvalidInput(str("xyz must have shape (H, W, 3), got ", shape_of(a)));
  FloatArray xyz = FloatArray::ensure(a);
  ByteArray valid = as_mask(valid_obj, "valid", a.shape(0), a.shape(1));
  return {xyz, valid};
}

v::RansacOptions ransac(double threshold, int max_iterations, std::uint64_t seed, double probability,
                        int refine_iterations) {
  v::RansacOptions o;
  o.threshold = threshold;
  o.max_iterations = max_iterations;
  o.seed = seed;
  o.probability = probability;
  o.refine_iterations = refine_iterations;
  o.validate();
  return o;
}

// A read-only numpy view of a vector member, kept alive by `owner`.
template <typename T>
py::array view(const std::vector<T>& data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array a(py::dtype::of<T>(), shape, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

template <typename T>
py::array_t<T> copy_out(const std::vector<T>& data, std::vector<py::ssize_t> shape) {
  py::array_t<T> a = pooled_array<T>(shape);
  std::copy(data.begin(), data.end(), a.mutable_data());
  return a;
}

std::vector<float> float_triples(py::handle h, const char* name) {
  const DoubleArray p = as_points(h, name);
  std::vector<float> out(static_cast<std::size_t>(p.size()));
  for (py::ssize_t i = 0; i < p.size(); ++i) {
    const double x = p.data()[i];
    if (!std::isfinite(x)) throw InvalidInput(str(name, " has a non-finite value at row ", i / 3));
    out[i] = static_cast<float>(x);
  }
  return out;
}

std::vector<std::uint8_t> colors_of(py::handle h, std::size_t n) {
  if (h.is_none()) return {};
  const py::array a = as_numeric(h, "colors");
  if (a.ndim() != 2 || a.shape(1) != 3 || static_cast<std::size_t>(a.shape(0)) != n)
    throw InvalidInput(str("colors must have shape (", n, ", 3), got ", shape_of(a)));
  if (a.dtype().kind() == 'f') {
    const DoubleArray d = DoubleArray::ensure(a);
    std::vector<std::uint8_t> out(d.size());
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      const double c = d.data()[i];
      if (!(c >= 0 && c <= 1)) throw InvalidInput(str("float colors must be in [0, 1], got ", c));
      out[i] = static_cast<std::uint8_t>(std::lround(c * 255));
    }
    return out;
  }
  const ByteArray b = ByteArray::ensure(a);
  return std::vector<std::uint8_t>(b.data(), b.data() + b.size());
}

}  // namespace

void bind_vision(py::module_& m) {
  py::class_<v::Intrinsics>(m, "Intrinsics", "Pinhole intrinsics in pixels (OpenCV convention: pixel centres at integers).")
      .def(py::init([](double fx, double fy, double cx, double cy) {
             v::Intrinsics K{fx, fy, cx, cy};
             K.validate();
             return K;
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"))
      .def_readonly("fx", &v::Intrinsics::fx)
      .def_readonly("fy", &v::Intrinsics::fy)
      .def_readonly("cx", &v::Intrinsics::cx)
      .def_readonly("cy", &v::Intrinsics::cy)
      .def_property_readonly("K", [](const v::Intrinsics& K) {
        Eigen::Matrix3d M;
        M << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
        return M;
      }, "The 3 x 3 camera matrix.")
      .def("__repr__", [](const v::Intrinsics& K) {
        return str("Intrinsics(fx=", K.fx, ", fy=", K.fy, ", cx=", K.cx, ", cy=", K.cy, ")");
      });

  m.def(
      "back_project",
      [](py::handle depth_obj, const v::Intrinsics& K, double zmin, double zmax, double depth_scale) {
        const py::array depth = as_numeric(depth_obj, "depth");
        if (depth.ndim() != 2) throw InvalidInput(str("depth must be a 2-D image (H, W), got ", shape_of(depth)));
        const int H = static_cast<int>(depth.shape(0)), W = static_cast<int>(depth.shape(1));
        if (H == 0 || W == 0) throw InvalidInput(str("depth image is empty ", shape_of(depth)));
        v::DepthRange range{zmin, zmax, depth_scale};
        py::array_t<float> xyz = pooled_array<float>({H, W, 3});
        py::array_t<std::uint8_t> valid = pooled_array<std::uint8_t>({H, W});
        std::size_t count = 0;
        const char kind = depth.dtype().kind();
        const auto size = depth.dtype().itemsize();
        if (kind == 'u' && size == 2) {
          auto d = py::array_t<std::uint16_t, py::array::c_style>::ensure(depth);
          py::gil_scoped_release release;
          count = v::back_project(d.data(), H, W, W, K, range, xyz.mutable_data(), valid.mutable_data());
        } else if (kind == 'f' && size == 4) {
          auto d = py::array_t<float, py::array::c_style>::ensure(depth);
          py::gil_scoped_release release;
          count = v::back_project(d.data(), H, W, W, K, range, xyz.mutable_data(), valid.mutable_data());
        } else if (kind == 'f' || kind == 'i' || kind == 'u') {
          auto d = DoubleArray::ensure(depth);
          py::gil_scoped_release release;
          count = v::back_project(d.data(), H, W, W, K, range, xyz.mutable_data(), valid.mutable_data());
        } else {
          throw InvalidInput(str("depth must be float or integer, got dtype ", std::string(py::str(depth.dtype()))));
        }
        py::array valid_bool = valid.view("bool");
        return py::make_tuple(xyz, valid_bool, count);
      },
      py::arg("depth"), py::arg("K"), py::arg("zmin"), py::arg("zmax"), py::arg("depth_scale"),
      "Organised back-projection: (xyz (H, W, 3) float32 with NaN where invalid, valid (H, W) bool, count).");

  m.def(
      "gather_valid",
      [](py::handle xyz_obj, py::handle valid_obj) {
        auto [xyz, valid] = as_organized(xyz_obj, valid_obj);
        const std::size_t total = static_cast<std::size_t>(valid.size());
        std::size_t n = 0;
        for (std::size_t i = 0; i < total; ++i) n += valid.data()[i] != 0;
        py::array_t<double> points = pooled_array<double>({static_cast<py::ssize_t>(n), 3});
        py::array_t<std::int64_t> pixels = pooled_array<std::int64_t>({static_cast<py::ssize_t>(n)});
        {
          py::gil_scoped_release release;
          v::gather_valid(xyz.data(), valid.data(), total, points.mutable_data(), pixels.mutable_data());
        }
        return py::make_tuple(points, pixels);
      },
      py::arg("xyz"), py::arg("valid"), "The valid points (N, 3) float64 and their pixel indices v * W + u.");

  m.def(
      "mesh_from_organized",
      [](py::handle xyz_obj, py::handle valid_obj, double max_edge, double max_depth_jump) {
        auto [xyz, valid] = as_organized(xyz_obj, valid_obj);
        const int H = static_cast<int>(xyz.shape(0)), W = static_cast<int>(xyz.shape(1));
        v::MeshOptions o{max_edge, max_depth_jump};
        const py::ssize_t pixels = static_cast<py::ssize_t>(H) * W;
        const py::ssize_t max_faces = 2 * static_cast<py::ssize_t>(H - 1) * std::max(W - 1, 0);
        py::array_t<float> vertices = pooled_array<float>({pixels, 3});
        py::array_t<std::int64_t> pixel = pooled_array<std::int64_t>({pixels});
        py::array_t<std::int32_t> faces = pooled_array<std::int32_t>({std::max<py::ssize_t>(max_faces, 1), 3});
        v::MeshCounts c;
        {
          py::gil_scoped_release release;
          c = v::mesh_from_organized(xyz.data(), valid.data(), H, W, o, vertices.mutable_data(), pixel.mutable_data(),
                                     faces.mutable_data());
        }
        // Views of the filled rows; the pooled blocks stay alive through them.
        auto rows = [](const py::array& a, std::size_t n) { return a[py::slice(0, static_cast<py::ssize_t>(n), 1)]; };
        return py::make_tuple(rows(vertices, c.vertices), rows(faces, c.faces), rows(pixel, c.vertices));
      },
      py::arg("xyz"), py::arg("valid"), py::arg("max_edge"), py::arg("max_depth_jump"),
      "Organised triangulation: (vertices (N, 3) float32, faces (M, 3) int32, pixel (N,) int64).");

  py::class_<v::Frame>(m, "Frame", "Canonical frame of a point set (PCA of its covariance).")
      .def_readonly("centroid", &v::Frame::centroid)
      .def_readonly("axes", &v::Frame::axes, "Principal axes as columns, by decreasing variance; right-handed.")
      .def_readonly("eigenvalues", &v::Frame::eigenvalues, "Covariance eigenvalues (1/N), decreasing.")
      .def_readonly("covariance", &v::Frame::covariance)
      .def_readonly("skewness", &v::Frame::skewness, "Third central moments along the first two axes.")
      .def_property_readonly("transform", &v::Frame::transform, "4 x 4 world-from-canonical [axes centroid; 0 1].")
      .def("__repr__", [](const v::Frame& f) {
        return str("Frame(centroid=[", f.centroid[0], ", ", f.centroid[1], ", ", f.centroid[2], "], eigenvalues=[",
                   f.eigenvalues[0], ", ", f.eigenvalues[1], ", ", f.eigenvalues[2], "])");
      });
  m.def(
      "canonical_frame",
      [](py::handle points_obj) {
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::canonical_frame(p.data(), static_cast<std::size_t>(p.shape(0)));
      },
      py::arg("points"),
      "PCA in double precision; axes signed by the third moment (heavier tail positive), right-handed.");

  py::class_<v::Plane>(m, "Plane", "Plane n . p + d = 0, |n| = 1, n towards the origin (d >= 0).")
      .def_readonly("normal", &v::Plane::normal)
      .def_readonly("d", &v::Plane::d)
      .def_property_readonly("inliers", [](py::object self) {
        const auto& p = self.cast<const v::Plane&>();
        return view(p.inliers, {static_cast<py::ssize_t>(p.inliers.size())}, self);
      }, "Indices of the inliers into the points, increasing (int64).")
      .def_readonly("rms", &v::Plane::rms, "RMS distance of the inliers.")
      .def_readonly("iterations", &v::Plane::iterations, "RANSAC hypotheses drawn (-1: not reported by PCL).")
      .def(
          "distance",
          [](const v::Plane& pl, py::handle points_obj) {
            const DoubleArray p = as_points(points_obj);
            py::array_t<double> out(p.shape(0));
            for (py::ssize_t i = 0; i < p.shape(0); ++i)
              out.mutable_data()[i] = pl.distance(Eigen::Map<const Eigen::Vector3d>(p.data() + 3 * i));
            return out;
          },
          py::arg("points"), "Signed distances (N,) of points (N, 3); positive on the normal's side.")
      .def("__repr__", [](const v::Plane& p) {
        return str("Plane(normal=[", p.normal[0], ", ", p.normal[1], ", ", p.normal[2], "], d=", p.d,
                   ", inliers=", p.inliers.size(), ", rms=", p.rms, ")");
      });

  py::class_<v::Line>(m, "Line", "3D line point + s direction; point is the inliers' centroid.")
      .def_readonly("point", &v::Line::point)
      .def_readonly("direction", &v::Line::direction)
      .def_property_readonly("inliers", [](py::object self) {
        const auto& l = self.cast<const v::Line&>();
        return view(l.inliers, {static_cast<py::ssize_t>(l.inliers.size())}, self);
      })
      .def_readonly("rms", &v::Line::rms)
      .def_readonly("iterations", &v::Line::iterations)
      .def_readonly("s_min", &v::Line::s_min, "Extent of the inliers along the direction.")
      .def_readonly("s_max", &v::Line::s_max)
      .def_property_readonly("endpoints", [](const v::Line& l) {
        Eigen::Matrix<double, 2, 3, Eigen::RowMajor> e;
        e.row(0) = l.point + l.s_min * l.direction;
        e.row(1) = l.point + l.s_max * l.direction;
        return e;
      }, "(2, 3): the segment the inliers span.")
      .def("__repr__", [](const v::Line& l) {
        return str("Line(point=[", l.point[0], ", ", l.point[1], ", ", l.point[2], "], direction=[", l.direction[0],
                   ", ", l.direction[1], ", ", l.direction[2], "], inliers=", l.inliers.size(), ")");
      });

  m.def(
      "fit_plane",
      [](py::handle points_obj, double threshold, int max_iterations, std::uint64_t seed, double probability,
         int refine_iterations, const std::string& backend) {
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        if (backend != "rvc" && backend != "pcl")
          throw InvalidInput(str("backend='", backend, "' must be 'rvc' or 'pcl'"));
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        const std::size_t n = static_cast<std::size_t>(p.shape(0));
        return backend == "pcl" ? v::fit_plane_pcl(p.data(), n, o) : v::fit_plane(p.data(), n, o);
      },
      py::arg("points"), py::kw_only(), py::arg("threshold"), py::arg("max_iterations") = 1000, py::arg("seed") = 0,
      py::arg("probability") = 0.999, py::arg("refine_iterations") = 5, py::arg("backend") = "rvc");
  m.def(
      "fit_planes",
      [](py::handle points_obj, int count, double threshold, std::size_t min_inliers, int max_iterations,
         std::uint64_t seed, double probability, int refine_iterations) {
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::fit_planes(p.data(), static_cast<std::size_t>(p.shape(0)), count, min_inliers, o);
      },
      py::arg("points"), py::arg("count"), py::kw_only(), py::arg("threshold"), py::arg("min_inliers") = 100,
      py::arg("max_iterations") = 1000, py::arg("seed") = 0, py::arg("probability") = 0.999,
      py::arg("refine_iterations") = 5);
  m.def(
      "fit_line",
      [](py::handle points_obj, double threshold, int max_iterations, std::uint64_t seed, double probability,
         int refine_iterations) {
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::fit_line(p.data(), static_cast<std::size_t>(p.shape(0)), o);
      },
      py::arg("points"), py::kw_only(), py::arg("threshold"), py::arg("max_iterations") = 1000, py::arg("seed") = 0,
      py::arg("probability") = 0.999, py::arg("refine_iterations") = 5);

  py::class_<v::Boundary>(m, "Boundary", "Outer contour of a mask, its 3D points, side lines and corners.")
      .def_property_readonly("contour", [](py::object self) {
        const auto& b = self.cast<const v::Boundary&>();
        return view(b.contour, {static_cast<py::ssize_t>(b.contour.size() / 2), 2}, self);
      }, "(M, 2) int pixels (u, v) in contour order.")
      .def_property_readonly("points", [](py::object self) {
        const auto& b = self.cast<const v::Boundary&>();
        return view(b.points, {static_cast<py::ssize_t>(b.points.size() / 3), 3}, self);
      }, "(K, 3) 3D points of the contour's valid pixels.")
      .def_property_readonly("polygon", [](py::object self) {
        const auto& b = self.cast<const v::Boundary&>();
        return view(b.polygon, {static_cast<py::ssize_t>(b.polygon.size())}, self);
      }, "Contour indices of the simplified polygon's vertices.")
      .def_readonly("lines", &v::Boundary::lines, "One Line per side, in contour order.")
      .def_property_readonly("corners", [](const v::Boundary& b) {
        py::array_t<double> c({static_cast<py::ssize_t>(b.corners.size()), py::ssize_t{3}});
        for (std::size_t i = 0; i < b.corners.size(); ++i)
          for (int k = 0; k < 3; ++k) c.mutable_data()[3 * i + k] = b.corners[i][k];
        return c;
      }, "(C, 3): corner i is where lines i and i + 1 (cyclically) meet.");
  m.def(
      "fit_boundary",
      [](py::handle xyz_obj, py::handle valid_obj, py::handle mask_obj, std::optional<v::Plane> plane,
         double line_threshold, double epsilon, double trim, int min_points, int close_radius, double max_parallel_deg,
         std::uint64_t seed) {
        auto [xyz, valid] = as_organized(xyz_obj, valid_obj);
        const ByteArray mask = as_mask(mask_obj, "mask", xyz.shape(0), xyz.shape(1));
        v::BoundaryOptions o{line_threshold, epsilon, trim, min_points, close_radius, max_parallel_deg, seed};
        py::gil_scoped_release release;
        return v::fit_boundary(xyz.data(), valid.data(), mask.data(), static_cast<int>(xyz.shape(0)),
                               static_cast<int>(xyz.shape(1)), plane, o);
      },
      py::arg("xyz"), py::arg("valid"), py::arg("mask"), py::arg("plane"), py::arg("line_threshold"),
      py::arg("epsilon"), py::arg("trim"), py::arg("min_points"), py::arg("close_radius"),
      py::arg("max_parallel_deg"), py::arg("seed"));
  m.def(
      "intersect_lines",
      [](const v::Line& a, const v::Line& b, double max_parallel_deg) { return v::intersect(a, b, max_parallel_deg); },
      py::arg("a"), py::arg("b"), py::arg("max_parallel_deg") = 20.0,
      "The midpoint of the common perpendicular of two lines; None when nearly parallel.");
  m.def(
      "label",
      [](py::handle mask_obj, int connectivity) {
        const ByteArray mask = as_mask(mask_obj, "mask");
        const int H = static_cast<int>(mask.shape(0)), W = static_cast<int>(mask.shape(1));
        if (H == 0 || W == 0) throw InvalidInput(str("mask is empty ", shape_of(mask)));
        py::array_t<std::int32_t> labels({H, W});
        const int count = v::label(mask.data(), H, W, connectivity, labels.mutable_data());
        return py::make_tuple(labels, count);
      },
      py::arg("mask"), py::arg("connectivity") = 8,
      "Connected components: (labels (H, W) int32 with 1..count, 0 background; count).");

  m.def(
      "write_cloud",
      [](const std::string& path, py::handle points, py::handle colors, bool binary) {
        v::CloudData c;
        c.points = float_triples(points, "points");
        c.colors = colors_of(colors, c.points.size() / 3);
        v::write_cloud(path, c, binary);
      },
      py::arg("path"), py::arg("points"), py::arg("colors") = py::none(), py::arg("binary") = true);
  m.def(
      "read_cloud",
      [](const std::string& path) {
        const v::CloudData c = v::read_cloud(path);
        const auto n = static_cast<py::ssize_t>(c.points.size() / 3);
        py::object colors = py::none();
        if (!c.colors.empty()) colors = copy_out(c.colors, {n, 3});
        return py::make_tuple(copy_out(c.points, {n, 3}), colors);
      },
      py::arg("path"));
  m.def(
      "write_mesh",
      [](const std::string& path, py::handle vertices, py::handle faces_obj, py::handle colors, bool binary) {
        v::MeshData mesh;
        mesh.vertices = float_triples(vertices, "vertices");
        mesh.colors = colors_of(colors, mesh.vertices.size() / 3);
        const py::array f = as_numeric(faces_obj, "faces");
        if (f.ndim() != 2 || f.shape(1) != 3) throw InvalidInput(str("faces must have shape (M, 3), got ", shape_of(f)));
        if (f.dtype().kind() != 'i' && f.dtype().kind() != 'u')
          throw InvalidInput(str("faces must be integers, got dtype ", std::string(py::str(f.dtype()))));
        auto fi = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(f);
        mesh.faces.resize(fi.size());
        for (py::ssize_t i = 0; i < fi.size(); ++i) {
          const std::int64_t x = fi.data()[i];
          if (x < 0 || x > std::numeric_limits<std::int32_t>::max())
            throw InvalidInput(str("face ", i / 3, " refers to vertex ", x, ", outside the mesh"));
          mesh.faces[i] = static_cast<std::int32_t>(x);
        }
        v::write_mesh(path, mesh, binary);
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::arg("colors") = py::none(),
      py::arg("binary") = true);
  m.def(
      "read_mesh",
      [](const std::string& path) {
        const v::MeshData d = v::read_mesh(path);
        const auto n = static_cast<py::ssize_t>(d.vertices.size() / 3);
        py::object colors = py::none();
        if (!d.colors.empty()) colors = copy_out(d.colors, {n, 3});
        return py::make_tuple(copy_out(d.vertices, {n, 3}),
                              copy_out(d.faces, {static_cast<py::ssize_t>(d.faces.size() / 3), 3}), colors);
      },
      py::arg("path"));
}

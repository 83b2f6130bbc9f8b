// Bindings of the camera tools: rendering views of textured meshes (rvc/vision/render.hpp),
// SIFT features and matching (features.hpp), chessboard calibration (calibration.hpp),
// ArUco markers (markers.hpp), dense depth from calibrated pairs (stereo.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "camera_args.hpp"
#include "rvc/error.hpp"
#include "rvc/vision/calibration.hpp"
#include "rvc/vision/features.hpp"
#include "rvc/vision/markers.hpp"
#include "rvc/vision/render.hpp"
#include "rvc/vision/stereo.hpp"
#include "rvc/vision/surface.hpp"

namespace py = pybind11;
namespace v = rvc::vision;
using rvc::InvalidInput;
using rvc::str;
using rvc::bindings::as_numeric;
using rvc::bindings::as_rows;
using rvc::bindings::DoubleRows;
using rvc::bindings::intrinsics_of;
using rvc::bindings::pose_of;
using rvc::bindings::shape_of;

namespace {

using Bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// A grey (H, W) uint8 image; an (H, W, 3) RGB one is converted with ITU-R 601 weights.
Bytes grey_of(py::handle h, const char* name) {
  const py::array a = as_numeric(h, name);
  if (a.ndim() == 3 && a.shape(2) == 3) {
    if (a.dtype().kind() != 'u' || a.dtype().itemsize() != 1)
      throw InvalidInput(str(name, " as a colour image must be uint8, got dtype ", std::string(py::str(a.dtype()))));
    const Bytes rgb = Bytes::ensure(a);
    Bytes g({a.shape(0), a.shape(1)});
    const std::uint8_t* s = rgb.data();
    std::uint8_t* d = g.mutable_data();
    for (py::ssize_t i = 0; i < g.size(); ++i)
      d[i] = static_cast<std::uint8_t>(std::lround(0.299 * s[3 * i] + 0.587 * s[3 * i + 1] + 0.114 * s[3 * i + 2]));
    return g;
  }
  if (a.ndim() != 2) throw InvalidInput(str(name, " must be (H, W) grey or (H, W, 3) RGB, got shape ", shape_of(a)));
  if (a.dtype().kind() != 'u' || a.dtype().itemsize() != 1)
    throw InvalidInput(str(name, " must be uint8, got dtype ", std::string(py::str(a.dtype()))));
  if (a.shape(0) == 0 || a.shape(1) == 0) throw InvalidInput(str(name, " is empty: shape ", shape_of(a)));
  return Bytes::ensure(a);
}

py::dict features_dict(const v::Features& f) {
  const auto n = static_cast<py::ssize_t>(f.size());
  py::array_t<double> kp({n, py::ssize_t{2}});
  std::copy(f.keypoints.begin(), f.keypoints.end(), kp.mutable_data());
  py::array_t<float> size(n), angle(n), desc({n, py::ssize_t{128}});
  std::copy(f.sizes.begin(), f.sizes.end(), size.mutable_data());
  std::copy(f.angles.begin(), f.angles.end(), angle.mutable_data());
  std::copy(f.descriptors.begin(), f.descriptors.end(), desc.mutable_data());
  py::dict d;
  d["keypoints"] = kp;
  d["sizes"] = size;
  d["angles"] = angle;
  d["descriptors"] = desc;
  return d;
}

}  // namespace

void bind_camera(py::module_& m) {
  m.def(
      "render_mesh",
      [](py::handle vertices_obj, py::handle faces_obj, py::handle K_obj, py::handle pose_obj, int width, int height,
         py::handle uv_obj, py::handle texture_obj, py::handle colors_obj, int supersample, double ambient,
         std::vector<int> background) {
        const v::Intrinsics K = intrinsics_of(K_obj);
        const v::Pose pose = pose_of(pose_obj);
        const DoubleRows V = as_rows(vertices_obj, "vertices", 3);
        const py::array fa = as_numeric(faces_obj, "faces");
        if (fa.ndim() != 2 || fa.shape(1) != 3) throw InvalidInput(str("faces must have shape (M, 3), got ", shape_of(fa)));
        if (fa.dtype().kind() == 'f') throw InvalidInput("faces must be integer vertex indices");
        const Indices F = Indices::ensure(fa);
        v::MeshView mesh;
        mesh.vertices = V.data();
        mesh.vertex_count = static_cast<std::size_t>(V.shape(0));
        mesh.faces = F.data();
        mesh.face_count = static_cast<std::size_t>(F.shape(0));
        DoubleRows uv;
        Bytes tex, colors;
        if (!uv_obj.is_none()) {
          uv = as_rows(uv_obj, "uv", 2);
          if (uv.shape(0) != V.shape(0))
            throw InvalidInput(str("uv has ", uv.shape(0), " rows, vertices ", V.shape(0)));
          if (texture_obj.is_none()) throw InvalidInput("uv needs a texture");
          const py::array ta = as_numeric(texture_obj, "texture");
          if (ta.ndim() != 3 || ta.shape(2) != 3 || ta.dtype().kind() != 'u' || ta.dtype().itemsize() != 1)
            throw InvalidInput(str("texture must be an (H, W, 3) uint8 image, got shape ", shape_of(ta), " dtype ",
                                   std::string(py::str(ta.dtype()))));
          tex = Bytes::ensure(ta);
          mesh.uv = uv.data();
          mesh.texture = tex.data();
          mesh.tex_height = static_cast<int>(ta.shape(0));
          mesh.tex_width = static_cast<int>(ta.shape(1));
        }
        if (!colors_obj.is_none()) {
          const py::array ca = as_numeric(colors_obj, "colors");
          if (ca.ndim() != 2 || ca.shape(1) != 3 || ca.shape(0) != V.shape(0) || ca.dtype().kind() != 'u' ||
              ca.dtype().itemsize() != 1)
            throw InvalidInput(str("colors must be (", V.shape(0), ", 3) uint8, got shape ", shape_of(ca)));
          colors = Bytes::ensure(ca);
          mesh.colors = colors.data();
        }
        v::RenderOptions o;
        o.width = width;
        o.height = height;
        o.supersample = supersample;
        o.ambient = ambient;
        if (background.size() != 3) throw InvalidInput(str("background must have 3 values, got ", background.size()));
        for (int c = 0; c < 3; ++c) {
          if (background[c] < 0 || background[c] > 255)
            throw InvalidInput(str("background[", c, "]=", background[c], " must lie in [0, 255]"));
          o.background[c] = static_cast<std::uint8_t>(background[c]);
        }
        o.validate();
        py::array_t<std::uint8_t> image({py::ssize_t{height}, py::ssize_t{width}, py::ssize_t{3}});
        py::array_t<float> depth({py::ssize_t{height}, py::ssize_t{width}});
        std::uint8_t* img = image.mutable_data();
        float* dep = depth.mutable_data();
        {
          py::gil_scoped_release release;
          v::render_mesh(mesh, K, pose, o, img, dep);
        }
        return py::make_tuple(image, depth);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("K"), py::arg("pose"), py::kw_only(), py::arg("width"),
      py::arg("height"), py::arg("uv") = py::none(), py::arg("texture") = py::none(), py::arg("colors") = py::none(),
      py::arg("supersample") = 3, py::arg("ambient") = 0.35, py::arg("background") = std::vector<int>{0, 0, 0},
      R"(Renders a triangle mesh seen from `pose` (world to camera) with intrinsics K.

Returns (image (H, W, 3) uint8, depth (H, W) float32 camera z, inf where empty). Give uv
(N, 2) in [0, 1] with texture (h, w, 3) uint8, or colors (N, 3) uint8 per vertex.)");

  m.def(
      "detect_sift",
      [](py::handle image_obj, int max_features, double contrast_threshold, double edge_threshold, double sigma) {
        const Bytes g = grey_of(image_obj, "image");
        v::SiftOptions o;
        o.max_features = max_features;
        o.contrast_threshold = contrast_threshold;
        o.edge_threshold = edge_threshold;
        o.sigma = sigma;
        v::Features f;
        {
          py::gil_scoped_release release;
          f = v::detect_sift(g.data(), static_cast<int>(g.shape(0)), static_cast<int>(g.shape(1)), o);
        }
        return features_dict(f);
      },
      py::arg("image"), py::kw_only(), py::arg("max_features") = 0, py::arg("contrast_threshold") = 0.04,
      py::arg("edge_threshold") = 10.0, py::arg("sigma") = 1.6,
      "SIFT keypoints of a grey or RGB uint8 image: dict of keypoints (N, 2) x, y pixels, sizes, angles, "
      "descriptors (N, 128) float32.");

  m.def(
      "match_descriptors",
      [](py::handle q_obj, py::handle t_obj, double ratio, bool cross_check) {
        const py::array qa = as_numeric(q_obj, "query"), ta = as_numeric(t_obj, "train");
        if (qa.ndim() != 2 || ta.ndim() != 2 || qa.shape(1) != ta.shape(1) || qa.shape(1) < 1)
          throw InvalidInput(str("descriptors must be (N, D) arrays of one D, got ", shape_of(qa), " and ",
                                 shape_of(ta)));
        const Floats q = Floats::ensure(qa), t = Floats::ensure(ta);
        v::Matches mt;
        {
          py::gil_scoped_release release;
          mt = v::match_descriptors(q.data(), static_cast<std::size_t>(q.shape(0)), t.data(),
                                    static_cast<std::size_t>(t.shape(0)), static_cast<int>(q.shape(1)), ratio,
                                    cross_check);
        }
        const auto n = static_cast<py::ssize_t>(mt.query.size());
        py::array_t<std::int64_t> pairs({n, py::ssize_t{2}});
        py::array_t<float> dist(n);
        for (py::ssize_t i = 0; i < n; ++i) {
          pairs.mutable_at(i, 0) = mt.query[static_cast<std::size_t>(i)];
          pairs.mutable_at(i, 1) = mt.train[static_cast<std::size_t>(i)];
          dist.mutable_at(i) = mt.distance[static_cast<std::size_t>(i)];
        }
        return py::make_tuple(pairs, dist);
      },
      py::arg("query"), py::arg("train"), py::kw_only(), py::arg("ratio") = 0.8, py::arg("cross_check") = false,
      "Exact L2 nearest neighbours with Lowe's ratio test: (pairs (K, 2) query/train indices, distances (K,)).");

  m.def(
      "find_chessboard",
      [](py::handle image_obj, std::pair<int, int> pattern) -> py::object {
        const Bytes g = grey_of(image_obj, "image");
        std::vector<double> corners;
        bool found;
        {
          py::gil_scoped_release release;
          found = v::find_chessboard({g.data(), static_cast<int>(g.shape(0)), static_cast<int>(g.shape(1))},
                                     pattern.first, pattern.second, corners);
        }
        if (!found) return py::none();
        py::array_t<double> out({static_cast<py::ssize_t>(corners.size() / 2), py::ssize_t{2}});
        std::copy(corners.begin(), corners.end(), out.mutable_data());
        return std::move(out);
      },
      py::arg("image"), py::arg("pattern"),
      "Subpixel inner corners (cols * rows, 2) of a chessboard with pattern = (cols, rows) inner corners, or None.");

  py::class_<v::ChessboardCalibration>(m, "ChessboardCalibration", "Intrinsics from chessboard views.")
      .def_readonly("K", &v::ChessboardCalibration::K)
      .def_readonly("distortion", &v::ChessboardCalibration::distortion, "OpenCV's (k1, k2, p1, p2, k3).")
      .def_readonly("rms_px", &v::ChessboardCalibration::rms_px)
      .def_readonly("used", &v::ChessboardCalibration::used, "Indices of the images that showed the board.")
      .def_readonly("poses", &v::ChessboardCalibration::poses, "Board-to-camera pose per used image.")
      .def("__repr__", [](const v::ChessboardCalibration& c) {
        return str("ChessboardCalibration(fx=", c.K.fx, ", fy=", c.K.fy, ", cx=", c.K.cx, ", cy=", c.K.cy,
                   ", rms_px=", c.rms_px, ", used=", c.used.size(), ")");
      });

  m.def(
      "calibrate_chessboard",
      [](py::sequence images_obj, std::pair<int, int> pattern, double square, bool fix_distortion) {
        std::vector<Bytes> keep;
        std::vector<v::GreyImage> images;
        for (std::size_t i = 0; i < images_obj.size(); ++i) {
          const std::string name = str("images[", i, "]");
          keep.push_back(grey_of(images_obj[i], name.c_str()));
          images.push_back({keep.back().data(), static_cast<int>(keep.back().shape(0)),
                            static_cast<int>(keep.back().shape(1))});
        }
        py::gil_scoped_release release;
        return v::calibrate_chessboard(images, pattern.first, pattern.second, square, fix_distortion);
      },
      py::arg("images"), py::arg("pattern"), py::arg("square"), py::kw_only(), py::arg("fix_distortion") = false,
      R"(Zhang's calibration (OpenCV calibrateCamera) from views of a chessboard with pattern =
(cols, rows) inner corners of side `square`; at least 3 views must show the board.)");

  m.def(
      "marker_image",
      [](int id, int side, const std::string& dictionary, int border_bits) {
        const std::vector<std::uint8_t> img = v::marker_image(dictionary, id, side, border_bits);
        py::array_t<std::uint8_t> out({py::ssize_t{side}, py::ssize_t{side}});
        std::copy(img.begin(), img.end(), out.mutable_data());
        return out;
      },
      py::arg("id"), py::arg("side"), py::kw_only(), py::arg("dictionary") = "4X4_50", py::arg("border_bits") = 1,
      "The (side, side) uint8 image of ArUco marker `id` (black 0, white 255), border included.");

  m.def(
      "detect_markers",
      [](py::handle image_obj, const std::string& dictionary) {
        const Bytes g = grey_of(image_obj, "image");
        v::MarkerDetections d;
        {
          py::gil_scoped_release release;
          d = v::detect_markers(g.data(), static_cast<int>(g.shape(0)), static_cast<int>(g.shape(1)), dictionary);
        }
        const auto n = static_cast<py::ssize_t>(d.ids.size());
        py::array_t<std::int64_t> ids(n);
        py::array_t<double> corners({n, py::ssize_t{4}, py::ssize_t{2}});
        std::copy(d.ids.begin(), d.ids.end(), ids.mutable_data());
        std::copy(d.corners.begin(), d.corners.end(), corners.mutable_data());
        return py::make_tuple(ids, corners);
      },
      py::arg("image"), py::kw_only(), py::arg("dictionary") = "4X4_50",
      "ArUco markers in a grey or RGB uint8 image: (ids (N,), corners (N, 4, 2) pixels, clockwise from the "
      "marker's top-left).");

  m.def(
      "pair_depth",
      [](py::handle image_a, py::handle K_a, py::handle pose_a, py::handle image_b, py::handle K_b,
         py::handle pose_b, double zmin, double zmax, int block_size, int uniqueness, int max_disparities) {
        const Bytes ga = grey_of(image_a, "image_a"), gb = grey_of(image_b, "image_b");
        v::StereoView a{ga.data(), static_cast<int>(ga.shape(1)), static_cast<int>(ga.shape(0)), intrinsics_of(K_a),
                        pose_of(pose_a)};
        v::StereoView b{gb.data(), static_cast<int>(gb.shape(1)), static_cast<int>(gb.shape(0)), intrinsics_of(K_b),
                        pose_of(pose_b)};
        v::StereoOptions o;
        o.zmin = zmin;
        o.zmax = zmax;
        o.block_size = block_size;
        o.uniqueness = uniqueness;
        o.max_disparities = max_disparities;
        py::array_t<float> depth({ga.shape(0), ga.shape(1)});
        float* out = depth.mutable_data();
        {
          py::gil_scoped_release release;
          v::pair_depth(a, b, o, out);
        }
        return depth;
      },
      py::arg("image_a"), py::arg("K_a"), py::arg("pose_a"), py::arg("image_b"), py::arg("K_b"), py::arg("pose_b"),
      py::kw_only(), py::arg("zmin"), py::arg("zmax"), py::arg("block_size") = 5, py::arg("uniqueness") = 10,
      py::arg("max_disparities") = 512,
      R"(Depth map (H, W) float32 of view a (camera z, NaN where unknown) from the calibrated pair (a, b):
rectified by rvc onto a plane parallel to the baseline, matched by OpenCV's StereoSGBM over the
disparities that the depth range [zmin, zmax] implies, triangulated and written back into view a.)");

  m.def(
      "consistent_depth",
      [](py::handle a_obj, py::handle b_obj, double tolerance) {
        const Floats a = Floats::ensure(as_numeric(a_obj, "a")), b = Floats::ensure(as_numeric(b_obj, "b"));
        if (a.ndim() != 2 || b.ndim() != 2 || a.shape(0) != b.shape(0) || a.shape(1) != b.shape(1))
          throw InvalidInput(str("depth maps must be 2-D of one shape, got ", shape_of(a), " and ", shape_of(b)));
        py::array_t<float> out({a.shape(0), a.shape(1)});
        v::consistent_depth(a.data(), b.data(), static_cast<int>(a.size()), tolerance, out.mutable_data());
        return out;
      },
      py::arg("a"), py::arg("b"), py::kw_only(), py::arg("tolerance") = 0.01,
      "Depths two maps agree on within tolerance (relative): their mean; NaN elsewhere.");

  m.def(
      "poisson_mesh",
      [](py::handle points_obj, py::handle normals_obj, py::handle colors_obj, int depth, double trim_distance) {
        const DoubleRows P = as_rows(points_obj, "points", 3), N = as_rows(normals_obj, "normals", 3);
        if (P.shape(0) != N.shape(0))
          throw InvalidInput(str("points has ", P.shape(0), " rows but normals has ", N.shape(0)));
        Bytes C;
        const bool has_colors = !colors_obj.is_none();
        if (has_colors) {
          const py::array ca = as_numeric(colors_obj, "colors");
          if (ca.ndim() != 2 || ca.shape(1) != 3 || ca.shape(0) != P.shape(0) || ca.dtype().kind() != 'u' ||
              ca.dtype().itemsize() != 1)
            throw InvalidInput(str("colors must be (", P.shape(0), ", 3) uint8, got shape ", shape_of(ca)));
          C = Bytes::ensure(ca);
        }
        v::PoissonOptions o;
        o.depth = depth;
        o.trim_distance = trim_distance;
        v::ColoredMesh mesh;
        {
          py::gil_scoped_release release;
          mesh = v::poisson_mesh(P.data(), N.data(), has_colors ? C.data() : nullptr,
                                 static_cast<std::size_t>(P.shape(0)), o);
        }
        const auto nv = static_cast<py::ssize_t>(mesh.vertices.size() / 3);
        const auto nf = static_cast<py::ssize_t>(mesh.faces.size() / 3);
        py::array_t<double> V({nv, py::ssize_t{3}});
        py::array_t<std::int64_t> F({nf, py::ssize_t{3}});
        std::copy(mesh.vertices.begin(), mesh.vertices.end(), V.mutable_data());
        std::copy(mesh.faces.begin(), mesh.faces.end(), F.mutable_data());
        py::object colors = py::none();
        if (!mesh.colors.empty()) {
          py::array_t<std::uint8_t> Cm({nv, py::ssize_t{3}});
          std::copy(mesh.colors.begin(), mesh.colors.end(), Cm.mutable_data());
          colors = Cm;
        }
        return py::make_tuple(V, F, colors);
      },
      py::arg("points"), py::arg("normals"), py::arg("colors") = py::none(), py::kw_only(), py::arg("depth") = 8,
      py::arg("trim_distance") = 0.0,
      "Poisson surface (PCL) of oriented points: (vertices (n, 3), faces (m, 3), colours (n, 3) uint8 or None); "
      "triangles with a vertex farther than trim_distance from every point are dropped (0: none).");
}

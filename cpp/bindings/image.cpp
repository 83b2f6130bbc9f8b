// Bindings of the 2D image analysis (rvc/vision/image.hpp): images are (H, W) numpy arrays
// of bool, uint8, uint16, float32 or float64; results keep the input's dtype.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <limits>
#include <string>

#include "arrays.hpp"
#include "rvc/error.hpp"
#include "rvc/vision/image.hpp"

namespace py = pybind11;
namespace v = rvc::vision;
using rvc::InvalidInput;
using rvc::str;
using rvc::bindings::as_numeric;
using rvc::bindings::shape_of;

namespace {

// A single-channel, non-empty (H, W) image.
py::array as_image(py::handle h, const char* name) {
  py::array a = as_numeric(h, name);
  if (a.ndim() == 3 && (a.shape(2) == 3 || a.shape(2) == 4))
    throw InvalidInput(str(name, " must be a single-channel (H, W) image, got shape ", shape_of(a),
                           " (a colour image: convert it to grey first)"));
  if (a.ndim() != 2) throw InvalidInput(str(name, " must be a 2-D array (H, W), got shape ", shape_of(a)));
  if (a.shape(0) == 0 || a.shape(1) == 0) throw InvalidInput(str(name, " is empty: shape ", shape_of(a)));
  if (a.shape(0) > std::numeric_limits<int>::max() / 2 || a.shape(1) > std::numeric_limits<int>::max() / 2)
    throw InvalidInput(str(name, " is too large: shape ", shape_of(a)));
  return a;
}

template <class T>
py::array_t<T, py::array::c_style | py::array::forcecast> contiguous(const py::array& a, const char* name) {
  auto c = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
  if constexpr (std::is_floating_point_v<T>) {
    const T* d = c.data();
    for (py::ssize_t i = 0; i < c.size(); ++i)
      if (!std::isfinite(d[i]))
        throw InvalidInput(str(name, " has a non-finite pixel ", d[i], " at (", i / c.shape(1), ", ", i % c.shape(1), ")"));
  }
  return c;
}

std::string dtype_name(const py::array& a) { return std::string(py::str(a.dtype())); }

[[noreturn]] void unsupported(const py::array& a, const char* name) {
  throw InvalidInput(str(name, " has dtype ", dtype_name(a), "; supported: bool, uint8, uint16, float32, float64"));
}

// Calls f(tag) with the image's element type: bool images as bytes.
template <class F>
auto dispatch(const py::array& a, const char* name, F&& f) {
  const char k = a.dtype().kind();
  const auto size = a.dtype().itemsize();
  if (k == 'b' || (k == 'u' && size == 1)) return f(std::uint8_t{});
  if (k == 'u' && size == 2) return f(std::uint16_t{});
  if (k == 'f' && size == 4) return f(float{});
  if (k == 'f' && size == 8) return f(double{});
  unsupported(a, name);
}

v::MorphOp parse_op(const std::string& op) {
  if (op == "erode") return v::MorphOp::erode;
  if (op == "dilate") return v::MorphOp::dilate;
  if (op == "open") return v::MorphOp::open;
  if (op == "close") return v::MorphOp::close;
  if (op == "tophat") return v::MorphOp::tophat;
  if (op == "bottomhat") return v::MorphOp::bottomhat;
  throw InvalidInput(str("unknown morphological operation '", op,
                         "'; expected erode, dilate, open, close, tophat or bottomhat"));
}

// An (H, W) mask as 0/1 bytes (any numeric dtype, nonzero = set).
py::array_t<std::uint8_t> as_bytes_mask(py::handle h, const char* name) {
  py::array a = as_image(h, name);
  if (a.dtype().kind() == 'b' || (a.dtype().kind() == 'u' && a.dtype().itemsize() == 1))
    return py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  return py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a.attr("__ne__")(0));
}

py::array as_bool(py::array_t<std::uint8_t> bytes) { return bytes.attr("view")("bool"); }

py::array column(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return std::move(a);
}

template <std::size_t C>
py::array columns(const std::vector<std::array<double, C>>& values) {
  py::array_t<double> a({static_cast<py::ssize_t>(values.size()), static_cast<py::ssize_t>(C)});
  double* d = a.mutable_data();
  for (const auto& row : values) d = std::copy(row.begin(), row.end(), d);
  return std::move(a);
}

}  // namespace

void bind_image(py::module_& m) {
  m.def(
      "disk",
      [](int radius) {
        const auto k = v::disk(radius);
        py::array_t<std::uint8_t> a({2 * radius + 1, 2 * radius + 1});
        std::copy(k.begin(), k.end(), a.mutable_data());
        return as_bool(a);
      },
      py::arg("radius"), "The exact disk x^2 + y^2 <= r^2 as a (2r+1, 2r+1) bool array.");

  m.def(
      "morphology",
      [](py::handle image, const std::string& op, int radius) -> py::array {
        const py::array a = as_image(image, "image");
        const v::MorphOp o = parse_op(op);
        if (radius < 1) throw InvalidInput(str("radius must be >= 1, got ", radius));
        const int H = static_cast<int>(a.shape(0)), W = static_cast<int>(a.shape(1));
        py::array out = dispatch(a, "image", [&](auto tag) -> py::array {
          using T = decltype(tag);
          const auto in = contiguous<T>(a, "image");
          py::array_t<T> res({a.shape(0), a.shape(1)});
          T* dst = res.mutable_data();
          {
            py::gil_scoped_release release;
            v::morphology<T>(in.data(), H, W, o, radius, dst);
          }
          return std::move(res);
        });
        return a.dtype().kind() == 'b' ? py::array(out.attr("view")("bool")) : out;
      },
      py::arg("image"), py::arg("op"), py::arg("radius"),
      "Grey-scale morphology with the exact disk of `radius`; the result has the input's dtype.");

  m.def(
      "fill_holes",
      [](py::handle mask) {
        const auto in = as_bytes_mask(mask, "mask");
        py::array_t<std::uint8_t> out({in.shape(0), in.shape(1)});
        std::uint8_t* dst = out.mutable_data();
        {
          py::gil_scoped_release release;
          v::fill_holes(in.data(), static_cast<int>(in.shape(0)), static_cast<int>(in.shape(1)), dst);
        }
        return as_bool(out);
      },
      py::arg("mask"), "The mask with its holes (background not 4-connected to the border) set.");

  m.def(
      "area_open",
      [](py::handle mask, int min_area, int connectivity) {
        const auto in = as_bytes_mask(mask, "mask");
        py::array_t<std::uint8_t> out({in.shape(0), in.shape(1)});
        std::uint8_t* dst = out.mutable_data();
        {
          py::gil_scoped_release release;
          v::area_open(in.data(), static_cast<int>(in.shape(0)), static_cast<int>(in.shape(1)), min_area,
                       connectivity, dst);
        }
        return as_bool(out);
      },
      py::arg("mask"), py::arg("min_area"), py::arg("connectivity") = 8,
      "The mask without its components of fewer than `min_area` pixels.");

  m.def(
      "otsu_threshold",
      [](py::handle image) {
        const py::array a = as_image(image, "image");
        return dispatch(a, "image", [&](auto tag) {
          using T = decltype(tag);
          const auto in = contiguous<T>(a, "image");
          py::gil_scoped_release release;
          return v::otsu_threshold<T>(in.data(), static_cast<std::size_t>(in.size()));
        });
      },
      py::arg("image"), "Otsu's threshold t: foreground is image > t.");

  m.def(
      "regionprops",
      [](py::handle labels_obj, py::object intensity_obj) {
        const py::array a = as_image(labels_obj, "labels");
        const char k = a.dtype().kind();
        if (k == 'f') throw InvalidInput(str("labels must be an integer or bool array, got dtype ", dtype_name(a)));
        if (k != 'b') {
          const py::object lo = a.attr("min")(), hi = a.attr("max")();
          if (lo.cast<double>() < 0) throw InvalidInput(str("labels must be >= 0, got ", lo.cast<double>()));
          if (hi.cast<double>() > 1e8) throw InvalidInput(str("labels must be <= 1e8, got ", hi.cast<double>()));
        }
        const auto labels = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>::ensure(a);
        py::array_t<double, py::array::c_style | py::array::forcecast> intensity;
        if (!intensity_obj.is_none()) {
          const py::array ia = as_image(intensity_obj, "intensity");
          if (ia.shape(0) != a.shape(0) || ia.shape(1) != a.shape(1))
            throw InvalidInput(str("intensity has shape ", shape_of(ia), ", labels ", shape_of(a)));
          intensity = contiguous<double>(ia, "intensity");
        }
        const double* ip = intensity_obj.is_none() ? nullptr : intensity.data();
        v::RegionProps p;
        {
          py::gil_scoped_release release;
          p = v::regionprops(labels.data(), static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), ip);
        }
        py::dict d;
        py::array_t<std::int32_t> label(p.count);
        for (int i = 0; i < p.count; ++i) label.mutable_data()[i] = i + 1;
        d["Label"] = label;
        d["Area"] = column(p.area);
        d["Centroid"] = columns(p.centroid);
        d["BoundingBox"] = columns(p.bounding_box);
        d["MajorAxisLength"] = column(p.major_axis);
        d["MinorAxisLength"] = column(p.minor_axis);
        d["Eccentricity"] = column(p.eccentricity);
        d["Orientation"] = column(p.orientation);
        d["Perimeter"] = column(p.perimeter);
        d["Circularity"] = column(p.circularity);
        d["EquivDiameter"] = column(p.equiv_diameter);
        d["ConvexArea"] = column(p.convex_area);
        d["Solidity"] = column(p.solidity);
        d["FilledArea"] = column(p.filled_area);
        d["Extent"] = column(p.extent);
        if (ip) {
          d["MeanIntensity"] = column(p.mean_intensity);
          d["MinIntensity"] = column(p.min_intensity);
          d["MaxIntensity"] = column(p.max_intensity);
          d["WeightedCentroid"] = columns(p.weighted_centroid);
        }
        return d;
      },
      py::arg("labels"), py::arg("intensity") = py::none(),
      "Region properties (MATLAB semantics, 0-based pixel coordinates) as a dict of arrays, one row per label "
      "1..max(labels).");
}

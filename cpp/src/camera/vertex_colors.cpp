// Best-view vertex colours: visibility from the rasteriser's z-buffer, the view angle from
// area-weighted vertex normals.
#include "rvc/camera/vertex_colors.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "rvc/camera/render.hpp"
#include "rvc/error.hpp"

namespace rvc::camera {

std::vector<std::uint8_t> best_view_colors(const double* vertices, std::size_t vertex_count, const std::int64_t* faces,
                                           std::size_t face_count, const std::vector<ColorView>& views) {
  using Eigen::Vector3d;
  std::vector<Vector3d> normal(vertex_count, Vector3d::Zero());
  for (std::size_t f = 0; f < face_count; ++f) {
    const std::int64_t* t = faces + 3 * f;
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= vertex_count)
        throw InvalidInput(str("face ", f, " refers to vertex ", t[k], " of ", vertex_count));
    const Vector3d a = Vector3d::Map(vertices + 3 * t[0]), b = Vector3d::Map(vertices + 3 * t[1]),
                   c = Vector3d::Map(vertices + 3 * t[2]);
    const Vector3d n = (b - a).cross(c - a);  // twice the area along the face normal
    for (int k = 0; k < 3; ++k) normal[t[k]] += n;
  }
  for (Vector3d& n : normal) n /= std::max(n.norm(), 1e-12);

  std::vector<double> best(vertex_count, -1.0);
  std::vector<std::uint8_t> colors(3 * vertex_count, 0);
  const std::vector<std::uint8_t> dummy(3 * vertex_count, 0);
  MeshView mesh;
  mesh.vertices = vertices;
  mesh.vertex_count = vertex_count;
  mesh.faces = faces;
  mesh.face_count = face_count;
  mesh.colors = dummy.data();
  std::vector<std::uint8_t> image;
  std::vector<float> depth;
  for (const ColorView& view : views) {
    const int w = view.width, h = view.height;
    if (!view.rgb || w <= 0 || h <= 0) throw InvalidInput(str("a view's image is empty (", h, " x ", w, ")"));
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.supersample = 1;
    image.resize(3 * static_cast<std::size_t>(w) * h);
    depth.resize(static_cast<std::size_t>(w) * h);
    render_mesh(mesh, view.K, view.pose, o, image.data(), depth.data());
    const Vector3d center = -view.pose.R.transpose() * view.pose.t;
    for (std::size_t i = 0; i < vertex_count; ++i) {
      const Vector3d X = Vector3d::Map(vertices + 3 * i);
      const Vector3d c = view.pose.R * X + view.pose.t;
      if (!(c.z() > 0)) continue;
      const double u = view.K.fx * c.x() / c.z() + view.K.cx, v = view.K.fy * c.y() / c.z() + view.K.cy;
      if (!(u >= 0 && u <= w - 1 && v >= 0 && v <= h - 1)) continue;
      const auto iu = static_cast<std::size_t>(std::lround(u)), iv = static_cast<std::size_t>(std::lround(v));
      if (!(c.z() <= depth[iv * w + iu] * 1.01)) continue;
      const Vector3d ray = center - X;
      const double score = std::fabs(normal[i].dot(ray)) / std::max(ray.norm(), 1e-12);
      if (!(score > best[i])) continue;
      best[i] = score;
      const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
      const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
      const double fx = u - x0, fy = v - y0;
      for (int k = 0; k < 3; ++k) {
        auto at = [&](int x, int y) {
          return static_cast<double>(view.rgb[(static_cast<std::size_t>(y) * w + x) * 3 + k]);
        };
        const double value =
            (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
        colors[3 * i + k] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  }
  return colors;
}

}  // namespace rvc::camera

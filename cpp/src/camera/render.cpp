// Z-buffered triangle rasterisation on a supersampled grid.
#include "rvc/camera/render.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

inline double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/// Bilinear lookup with clamped edges; (u, v) in [0, 1], texel centres at (i + 0.5) / size.
inline void sample_texture(const MeshView& m, double u, double v, double out[3]) {
  const double x = std::clamp(u, 0.0, 1.0) * m.tex_width - 0.5;
  const double y = std::clamp(v, 0.0, 1.0) * m.tex_height - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const int xa = std::clamp(x0, 0, m.tex_width - 1), xb = std::clamp(x0 + 1, 0, m.tex_width - 1);
  const int ya = std::clamp(y0, 0, m.tex_height - 1), yb = std::clamp(y0 + 1, 0, m.tex_height - 1);
  const std::uint8_t* t = m.texture;
  const std::size_t w = static_cast<std::size_t>(m.tex_width);
  const std::uint8_t* p00 = t + 3 * (static_cast<std::size_t>(ya) * w + xa);
  const std::uint8_t* p01 = t + 3 * (static_cast<std::size_t>(ya) * w + xb);
  const std::uint8_t* p10 = t + 3 * (static_cast<std::size_t>(yb) * w + xa);
  const std::uint8_t* p11 = t + 3 * (static_cast<std::size_t>(yb) * w + xb);
  for (int c = 0; c < 3; ++c)
    out[c] = (1 - fy) * ((1 - fx) * p00[c] + fx * p01[c]) + fy * ((1 - fx) * p10[c] + fx * p11[c]);
}

}  // namespace

void RenderOptions::validate() const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InvalidInput(str("image size ", width, " x ", height, " must lie in [1, 16384] per side"));
  if (supersample < 1 || supersample > 8) throw InvalidInput(str("supersample=", supersample, " must lie in [1, 8]"));
  const double samples = static_cast<double>(width) * height * supersample * supersample;
  if (samples > 1.5e8)
    throw InvalidInput(str(width, " x ", height, " pixels with ", supersample, " x ", supersample,
                           " supersampling need ", samples, " samples; the limit is 1.5e8"));
  if (!(ambient >= 0.0 && ambient <= 1.0)) throw InvalidInput(str("ambient=", ambient, " must lie in [0, 1]"));
  if (!(near > 0.0) || !std::isfinite(near)) throw InvalidInput(str("near=", near, " must be finite and positive"));
}

void MeshView::validate() const {
  if (vertex_count == 0 || face_count == 0)
    throw InvalidInput(str("the mesh is empty: ", vertex_count, " vertices, ", face_count, " faces"));
  for (std::size_t i = 0; i < 3 * vertex_count; ++i)
    if (!std::isfinite(vertices[i])) throw InvalidInput(str("vertex ", i / 3, " is not finite"));
  for (std::size_t i = 0; i < 3 * face_count; ++i)
    if (faces[i] < 0 || static_cast<std::size_t>(faces[i]) >= vertex_count)
      throw InvalidInput(str("face ", i / 3, " refers to vertex ", faces[i], "; the mesh has ", vertex_count));
  if ((uv == nullptr) == (colors == nullptr))
    throw InvalidInput("give either texture coordinates with a texture, or vertex colours");
  if (uv != nullptr) {
    if (texture == nullptr || tex_width < 1 || tex_height < 1)
      throw InvalidInput(str("texture coordinates need a non-empty texture, got ", tex_height, " x ", tex_width));
    for (std::size_t i = 0; i < 2 * vertex_count; ++i)
      if (!std::isfinite(uv[i])) throw InvalidInput(str("uv of vertex ", i / 2, " is not finite"));
  }
}

void render_mesh(const MeshView& mesh, const Intrinsics& K, const Pose& pose, const RenderOptions& o,
                 std::uint8_t* image, float* depth) {
  K.validate();
  o.validate();
  mesh.validate();
  const int s = o.supersample;
  const int W = o.width * s, H = o.height * s;
  const std::size_t samples = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  std::vector<float> zbuf(samples, std::numeric_limits<float>::infinity());
  std::vector<std::uint8_t> cbuf(3 * samples);
  for (std::size_t i = 0; i < samples; ++i)
    for (int c = 0; c < 3; ++c) cbuf[3 * i + c] = o.background[c];

  std::vector<Eigen::Vector3d> cam(mesh.vertex_count);
  for (std::size_t i = 0; i < mesh.vertex_count; ++i)
    cam[i] = pose.R * Eigen::Vector3d::Map(mesh.vertices + 3 * i) + pose.t;
  // Sample j of a row sits at pixel coordinate (j + 0.5) / s - 0.5.
  auto to_sample = [s](double pixel) { return (pixel + 0.5) * s - 0.5; };

  for (std::size_t f = 0; f < mesh.face_count; ++f) {
    const std::int64_t* idx = mesh.faces + 3 * f;
    const Eigen::Vector3d& c0 = cam[static_cast<std::size_t>(idx[0])];
    const Eigen::Vector3d& c1 = cam[static_cast<std::size_t>(idx[1])];
    const Eigen::Vector3d& c2 = cam[static_cast<std::size_t>(idx[2])];
    if (c0.z() < o.near || c1.z() < o.near || c2.z() < o.near) continue;
    const double x0 = to_sample(K.fx * c0.x() / c0.z() + K.cx), y0 = to_sample(K.fy * c0.y() / c0.z() + K.cy);
    const double x1 = to_sample(K.fx * c1.x() / c1.z() + K.cx), y1 = to_sample(K.fy * c1.y() / c1.z() + K.cy);
    const double x2 = to_sample(K.fx * c2.x() / c2.z() + K.cx), y2 = to_sample(K.fy * c2.y() / c2.z() + K.cy);
    const double area = edge(x0, y0, x1, y1, x2, y2);
    if (!(std::abs(area) > 1e-12)) continue;
    // The box of samples the triangle covers, clamped in double before any cast (a vertex
    // just beyond `near` can project arbitrarily far).
    const double bx0 = std::max(0.0, std::ceil(std::min({x0, x1, x2})));
    const double bx1 = std::min(W - 1.0, std::floor(std::max({x0, x1, x2})));
    const double by0 = std::max(0.0, std::ceil(std::min({y0, y1, y2})));
    const double by1 = std::min(H - 1.0, std::floor(std::max({y0, y1, y2})));
    if (!(bx0 <= bx1 && by0 <= by1)) continue;
    const int jx0 = static_cast<int>(bx0), jx1 = static_cast<int>(bx1);
    const int jy0 = static_cast<int>(by0), jy1 = static_cast<int>(by1);
    const Eigen::Vector3d normal = (c1 - c0).cross(c2 - c0).normalized();
    const Eigen::Vector3d view = -((c0 + c1 + c2) / 3.0).normalized();
    const double shade = o.ambient + (1.0 - o.ambient) * std::abs(normal.dot(view));
    const double iz0 = 1.0 / c0.z(), iz1 = 1.0 / c1.z(), iz2 = 1.0 / c2.z();
    const double inv_area = 1.0 / area;
    for (int jy = jy0; jy <= jy1; ++jy) {
      for (int jx = jx0; jx <= jx1; ++jx) {
        const double b0 = edge(x1, y1, x2, y2, jx, jy) * inv_area;
        const double b1 = edge(x2, y2, x0, y0, jx, jy) * inv_area;
        const double b2 = 1.0 - b0 - b1;
        if (b0 < 0.0 || b1 < 0.0 || b2 < 0.0) continue;
        const double inv_z = b0 * iz0 + b1 * iz1 + b2 * iz2;
        const double z = 1.0 / inv_z;
        const std::size_t k = static_cast<std::size_t>(jy) * static_cast<std::size_t>(W) + static_cast<std::size_t>(jx);
        if (!(z < zbuf[k])) continue;
        zbuf[k] = static_cast<float>(z);
        const double w0 = b0 * iz0 * z, w1 = b1 * iz1 * z, w2 = b2 * iz2 * z;  // perspective-correct
        double rgb[3];
        const auto i0 = static_cast<std::size_t>(idx[0]), i1 = static_cast<std::size_t>(idx[1]),
                   i2 = static_cast<std::size_t>(idx[2]);
        if (mesh.uv != nullptr) {
          const double u = w0 * mesh.uv[2 * i0] + w1 * mesh.uv[2 * i1] + w2 * mesh.uv[2 * i2];
          const double v = w0 * mesh.uv[2 * i0 + 1] + w1 * mesh.uv[2 * i1 + 1] + w2 * mesh.uv[2 * i2 + 1];
          sample_texture(mesh, u, v, rgb);
        } else {
          for (int c = 0; c < 3; ++c)
            rgb[c] = w0 * mesh.colors[3 * i0 + c] + w1 * mesh.colors[3 * i1 + c] + w2 * mesh.colors[3 * i2 + c];
        }
        for (int c = 0; c < 3; ++c)
          cbuf[3 * k + c] = static_cast<std::uint8_t>(std::clamp(std::lround(rgb[c] * shade), 0L, 255L));
      }
    }
  }

  // Box filter down to pixels; depth from the sample nearest the pixel centre.
  const int centre = s / 2;
  const double inv = 1.0 / (s * s);
  for (int py = 0; py < o.height; ++py) {
    for (int px = 0; px < o.width; ++px) {
      unsigned sum[3] = {0, 0, 0};
      for (int a = 0; a < s; ++a) {
        const std::uint8_t* row = cbuf.data() + 3 * (static_cast<std::size_t>(py * s + a) * W + px * s);
        for (int b = 0; b < s; ++b)
          for (int c = 0; c < 3; ++c) sum[c] += row[3 * b + c];
      }
      const std::size_t out = static_cast<std::size_t>(py) * o.width + px;
      for (int c = 0; c < 3; ++c) image[3 * out + c] = static_cast<std::uint8_t>(std::lround(sum[c] * inv));
      if (depth) depth[out] = zbuf[static_cast<std::size_t>(py * s + centre) * W + px * s + centre];
    }
  }
}

}  // namespace rvc::camera

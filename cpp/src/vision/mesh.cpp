#include "rvc/vision/mesh.hpp"

#include <cmath>
#include <cstring>
#include <thread>

#include "rvc/error.hpp"

namespace rvc::vision {
namespace {

struct EdgeTest {
  float max_edge2;  // squared; infinity: none
  float jump;       // relative; infinity: none
  const float* xyz;

  template <bool kEdge>
  bool ok(std::int64_t i, std::int64_t j) const {
    const float* p = xyz + 3 * i;
    const float* q = xyz + 3 * j;
    const float dz = p[2] - q[2];
    if (std::fabs(dz) > jump * std::fmin(p[2], q[2])) return false;
    if constexpr (kEdge) {
      const float dx = p[0] - q[0], dy = p[1] - q[1];
      return dx * dx + dy * dy + dz * dz <= max_edge2;
    }
    return true;
  }
};

// Faces of the cells of rows [r0, r1) (cell row r spans pixel rows r and r + 1) written at
// `out`; returns the number of indices written.
template <bool kEdge>
std::size_t cells(const std::int32_t* index, int r0, int r1, int width, const EdgeTest& e, std::int32_t* out) {
  std::int32_t* w = out;
  auto put = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    w[0] = index[i], w[1] = index[j], w[2] = index[k];
    w += 3;
  };
  for (int r = r0; r < r1; ++r) {
    const std::int64_t row = static_cast<std::int64_t>(r) * width;
    for (int c = 0; c + 1 < width; ++c) {
      const std::int64_t a = row + c, b = a + 1, cc = a + width, d = cc + 1;
      const int mask = (index[a] >= 0) | ((index[b] >= 0) << 1) | ((index[cc] >= 0) << 2) | ((index[d] >= 0) << 3);
      if (mask == 15) {
        const bool bc = e.template ok<kEdge>(b, cc);
        if (bc && e.template ok<kEdge>(a, cc) && e.template ok<kEdge>(a, b)) put(a, cc, b);
        if (bc && e.template ok<kEdge>(cc, d) && e.template ok<kEdge>(b, d)) put(b, cc, d);
        continue;
      }
      auto tri = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
        if (e.template ok<kEdge>(i, j) && e.template ok<kEdge>(j, k) && e.template ok<kEdge>(k, i)) put(i, j, k);
      };
      switch (mask) {
        case 14:
          tri(b, cc, d);
          break;  // a missing
        case 13:
          tri(a, cc, d);
          break;  // b missing
        case 11:
          tri(a, d, b);
          break;  // c missing
        case 7:
          tri(a, cc, b);
          break;  // d missing
        default:
          break;
      }
    }
  }
  return static_cast<std::size_t>(w - out);
}

}  // namespace

MeshCounts mesh_from_organized(const float* xyz, const std::uint8_t* valid, int height, int width,
                               const MeshOptions& options, float* vertices, std::int64_t* pixel, std::int32_t* faces) {
  if (height <= 0 || width <= 0) throw InvalidInput(str("organised cloud is empty (", height, " x ", width, ")"));
  if (std::isnan(options.max_edge)) throw InvalidInput("max_edge is NaN");
  if (std::isnan(options.max_depth_jump)) throw InvalidInput("max_depth_jump is NaN");
  const std::size_t pixels = static_cast<std::size_t>(height) * width;
  if (pixels > static_cast<std::size_t>(INT32_MAX))
    throw InvalidInput(str("organised cloud has ", pixels, " pixels, more than the 2^31 - 1 a mesh indexes"));
  MeshCounts counts;
  std::vector<std::int32_t> index(pixels);
  std::int32_t n = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
    // A valid pixel needs finite coordinates and z > 0; anything else is treated as invalid.
    const bool ok = valid[i] && std::isfinite(x + y + z) && z > 0;
    if (!ok) {
      index[i] = -1;
      continue;
    }
    vertices[3 * n] = x, vertices[3 * n + 1] = y, vertices[3 * n + 2] = z;
    pixel[n] = static_cast<std::int64_t>(i);
    index[i] = n++;
  }
  counts.vertices = static_cast<std::size_t>(n);
  const int cell_rows = height - 1;
  if (cell_rows <= 0 || width < 2) return counts;
  const double me = options.max_edge;
  const bool edge = me > 0 && std::isfinite(me);
  const EdgeTest e{edge ? static_cast<float>(me * me) : INFINITY,
                   options.max_depth_jump > 0 ? static_cast<float>(options.max_depth_jump) : INFINITY, xyz};
  auto run = [&](int r0, int r1, std::int32_t* out) {
    return edge ? cells<true>(index.data(), r0, r1, width, e, out) : cells<false>(index.data(), r0, r1, width, e, out);
  };
  if (pixels < 100000) {
    counts.faces = run(0, cell_rows, faces) / 3;
    return counts;
  }
  // Two halves in parallel; the second writes after the most the first can produce, then moves down.
  const int mid = cell_rows / 2;
  std::int32_t* second_out = faces + 6 * static_cast<std::size_t>(mid) * (width - 1);
  std::size_t second = 0;
  std::thread worker([&] { second = run(mid, cell_rows, second_out); });
  const std::size_t first = run(0, mid, faces);
  worker.join();
  if (faces + first != second_out) std::memmove(faces + first, second_out, second * sizeof(std::int32_t));
  counts.faces = (first + second) / 3;
  return counts;
}

Mesh mesh_from_organized(const float* xyz, const std::uint8_t* valid, int height, int width,
                         const MeshOptions& options) {
  if (height <= 0 || width <= 0) throw InvalidInput(str("organised cloud is empty (", height, " x ", width, ")"));
  const std::size_t pixels = static_cast<std::size_t>(height) * width;
  Mesh mesh;
  mesh.vertices.resize(3 * pixels);
  mesh.pixel.resize(pixels);
  mesh.faces.resize(6 * static_cast<std::size_t>(height - 1) * static_cast<std::size_t>(width > 1 ? width - 1 : 0));
  const MeshCounts c = mesh_from_organized(xyz, valid, height, width, options, mesh.vertices.data(), mesh.pixel.data(),
                                           mesh.faces.data());
  mesh.vertices.resize(3 * c.vertices);
  mesh.pixel.resize(c.vertices);
  mesh.faces.resize(3 * c.faces);
  return mesh;
}

}  // namespace rvc::vision

#include "rvc/vision/mesh.hpp"

#include <cmath>
#include <thread>

#include "rvc/error.hpp"

namespace rvc::vision {
namespace {

struct EdgeTest {
  float max_edge2;  // squared; infinity: none
  float jump;       // relative; 0: none
  const float* xyz;

  bool ok(std::int64_t i, std::int64_t j) const {
    const float* p = xyz + 3 * i;
    const float* q = xyz + 3 * j;
    const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
    if (dx * dx + dy * dy + dz * dz > max_edge2) return false;
    return !(std::fabs(dz) > jump * std::fmin(p[2], q[2]));
  }
};

// Faces of the cells of rows [r0, r1) (cell row r spans pixel rows r and r + 1).
void cells(const std::uint8_t* valid, const std::int32_t* index, int r0, int r1, int width, const EdgeTest& e,
           std::vector<std::int32_t>& faces) {
  auto tri = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    if (e.ok(i, j) && e.ok(j, k) && e.ok(k, i)) {
      faces.push_back(index[i]);
      faces.push_back(index[j]);
      faces.push_back(index[k]);
    }
  };
  for (int r = r0; r < r1; ++r) {
    const std::int64_t row = static_cast<std::int64_t>(r) * width;
    for (int c = 0; c + 1 < width; ++c) {
      const std::int64_t a = row + c, b = a + 1, cc = a + width, d = cc + 1;
      const int mask = valid[a] | (valid[b] << 1) | (valid[cc] << 2) | (valid[d] << 3);
      switch (mask) {
        case 15:
          tri(a, cc, b);
          tri(b, cc, d);
          break;
        case 14: tri(b, cc, d); break;   // a missing
        case 13: tri(a, cc, d); break;   // b missing
        case 11: tri(a, d, b); break;    // c missing
        case 7: tri(a, cc, b); break;    // d missing
        default: break;
      }
    }
  }
}

}  // namespace

Mesh mesh_from_organized(const float* xyz, const std::uint8_t* valid, int height, int width,
                         const MeshOptions& options) {
  if (height <= 0 || width <= 0) throw InvalidInput(str("organised cloud is empty (", height, " x ", width, ")"));
  if (std::isnan(options.max_edge)) throw InvalidInput("max_edge is NaN");
  if (std::isnan(options.max_depth_jump)) throw InvalidInput("max_depth_jump is NaN");
  const std::size_t pixels = static_cast<std::size_t>(height) * width;
  if (pixels > static_cast<std::size_t>(INT32_MAX))
    throw InvalidInput(str("organised cloud has ", pixels, " pixels, more than the 2^31 - 1 a mesh indexes"));
  Mesh mesh;
  std::vector<std::int32_t> index(pixels);
  std::int32_t n = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    // A valid pixel needs finite coordinates; anything else is treated as invalid.
    const bool ok = valid[i] && std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) &&
                    std::isfinite(xyz[3 * i + 2]);
    index[i] = ok ? n++ : -1;
  }
  std::vector<std::uint8_t> usable(pixels);
  for (std::size_t i = 0; i < pixels; ++i) usable[i] = index[i] >= 0;
  mesh.vertices.resize(3 * static_cast<std::size_t>(n));
  mesh.pixel.resize(n);
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::int32_t k = index[i];
    if (k < 0) continue;
    mesh.vertices[3 * k] = xyz[3 * i];
    mesh.vertices[3 * k + 1] = xyz[3 * i + 1];
    mesh.vertices[3 * k + 2] = xyz[3 * i + 2];
    mesh.pixel[k] = static_cast<std::int64_t>(i);
  }
  const double me = options.max_edge;
  EdgeTest e{(me > 0 && std::isfinite(me)) ? static_cast<float>(me * me) : INFINITY,
             options.max_depth_jump > 0 ? static_cast<float>(options.max_depth_jump) : INFINITY, xyz};
  const int cell_rows = height - 1;
  if (cell_rows <= 0) return mesh;
  if (pixels < 100000) {
    mesh.faces.reserve(6 * static_cast<std::size_t>(cell_rows) * (width - 1));
    cells(usable.data(), index.data(), 0, cell_rows, width, e, mesh.faces);
    return mesh;
  }
  const int mid = cell_rows / 2;
  std::vector<std::int32_t> second;
  std::thread worker([&] {
    second.reserve(6 * static_cast<std::size_t>(cell_rows - mid) * (width - 1));
    cells(usable.data(), index.data(), mid, cell_rows, width, e, second);
  });
  mesh.faces.reserve(6 * static_cast<std::size_t>(cell_rows) * (width - 1));
  cells(usable.data(), index.data(), 0, mid, width, e, mesh.faces);
  worker.join();
  mesh.faces.insert(mesh.faces.end(), second.begin(), second.end());
  return mesh;
}

}  // namespace rvc::vision

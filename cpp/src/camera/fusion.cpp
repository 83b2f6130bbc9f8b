// Voxel fusion: one integer key per cell, a sort, and means over runs of equal keys.
#include "rvc/camera/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "rvc/error.hpp"

namespace rvc::camera {

FusedCloud fuse_voxels(const double* points, const double* normals, const std::uint8_t* colors, std::size_t n,
                       double voxel) {
  if (!(std::isfinite(voxel) && voxel > 0)) throw InvalidInput(str("voxel=", voxel, " must be finite and > 0"));
  FusedCloud out;
  if (n == 0) return out;
  // Cells as integers: |p / voxel| must stay well inside int64.
  constexpr double kMaxCell = 4.0e18;
  std::vector<std::int64_t> cell(3 * n);
  std::int64_t lo[3] = {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
                        std::numeric_limits<std::int64_t>::max()};
  std::int64_t hi[3] = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
                        std::numeric_limits<std::int64_t>::min()};
  for (std::size_t i = 0; i < 3 * n; ++i) {
    const double c = std::floor(points[i] / voxel);
    if (!std::isfinite(points[i])) throw InvalidInput(str("point ", i / 3, " is not finite"));
    if (std::fabs(c) > kMaxCell)
      throw InvalidInput(str("point ", i / 3, " lies ", std::fabs(c), " voxels from the origin (limit ", kMaxCell,
                             "): choose a larger voxel"));
    cell[i] = static_cast<std::int64_t>(c);
    lo[i % 3] = std::min(lo[i % 3], cell[i]);
    hi[i % 3] = std::max(hi[i % 3], cell[i]);
  }
  // key = ((x - x0) sy + (y - y0)) sz + (z - z0) must fit in 63 bits.
  long double cells = 1;
  std::int64_t span[3];
  for (int k = 0; k < 3; ++k) {
    span[k] = hi[k] - lo[k] + 1;
    cells *= static_cast<long double>(span[k]);
  }
  if (cells > static_cast<long double>(std::numeric_limits<std::int64_t>::max()))
    throw InvalidInput(str("the cloud spans ", span[0], " x ", span[1], " x ", span[2],
                           " voxels, more than a 63-bit key numbers: choose a larger voxel"));
  std::vector<std::pair<std::int64_t, std::size_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i)
    keyed[i] = {((cell[3 * i] - lo[0]) * span[1] + (cell[3 * i + 1] - lo[1])) * span[2] + (cell[3 * i + 2] - lo[2]), i};
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;
    double p[3] = {0, 0, 0}, q[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    for (; b < n && keyed[b].first == keyed[a].first; ++b) {
      const std::size_t i = keyed[b].second;
      for (int k = 0; k < 3; ++k) {
        p[k] += points[3 * i + k];
        q[k] += normals[3 * i + k];
        if (colors) c[k] += colors[3 * i + k];
      }
    }
    const double count = static_cast<double>(b - a);
    const double norm = std::max(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), 1e-12);
    for (int k = 0; k < 3; ++k) {
      out.points.push_back(p[k] / count);
      out.normals.push_back(q[k] / norm);
      if (colors) out.colors.push_back(static_cast<std::uint8_t>(std::clamp(std::lround(c[k] / count), 0L, 255L)));
    }
    a = b;
  }
  return out;
}

}  // namespace rvc::camera

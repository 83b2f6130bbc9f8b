// Fusion of oriented, coloured points from many views on a voxel grid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rvc::camera {

struct FusedCloud {
  std::vector<double> points;        ///< m x 3: the mean point of each occupied voxel
  std::vector<double> normals;       ///< m x 3: the mean normal, renormalised
  std::vector<std::uint8_t> colors;  ///< m x 3: the mean colour, rounded (empty without colours)
};

/// Means per voxel (cubes of edge `voxel` aligned with the origin) of n points (n x 3), their
/// normals (n x 3) and optional colours (n x 3 bytes), voxels in increasing order of their
/// (x, y, z) cell. Throws InvalidInput for a voxel that is not finite and positive, a
/// non-finite point, or a grid whose cells cannot be numbered in 63 bits (it names the
/// span in cells).
FusedCloud fuse_voxels(const double* points, const double* normals, const std::uint8_t* colors, std::size_t n,
                       double voxel);

}  // namespace rvc::camera

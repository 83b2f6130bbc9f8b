// Point cloud and mesh files through PCL: PLY (ASCII or binary) and PCD for clouds, PLY
// and OBJ for meshes. The format follows the file's extension.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rvc::vision {

/// Points (3 floats each) and optional colours (3 bytes each, RGB; empty when none).
struct CloudData {
  std::vector<float> points;
  std::vector<std::uint8_t> colors;
};

struct MeshData {
  std::vector<float> vertices;
  std::vector<std::uint8_t> colors;
  std::vector<std::int32_t> faces;  ///< triangles, 3 indices each
};

/// Writes `.ply` or `.pcd` (binary when `binary`). Throws InvalidInput for another
/// extension, an unwritable path, or colours of the wrong size.
void write_cloud(const std::string& path, const CloudData& cloud, bool binary);
CloudData read_cloud(const std::string& path);

/// Writes `.ply` (binary when `binary`) or `.obj` (always ASCII; colours are not part of OBJ).
void write_mesh(const std::string& path, const MeshData& mesh, bool binary);
/// Reads `.ply` or `.obj`; polygons with more than 3 vertices are fanned into triangles.
MeshData read_mesh(const std::string& path);

}  // namespace rvc::vision

// Triangle mesh of an organised point cloud: two triangles per 2 x 2 pixel cell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rvc::vision {

struct MeshOptions {
  /// Longest edge kept (metres); <= 0 or infinite: no absolute limit.
  double max_edge = 0.0;
  /// An edge whose depth jump exceeds this fraction of its nearer depth is a discontinuity
  /// (occlusion boundary) and is not bridged; <= 0 disables the test.
  double max_depth_jump = 0.05;
};

/// vertices: the valid pixels in row-major order (float xyz); pixel[i]: the pixel index
/// (v * W + u) of vertex i; faces: vertex indices, counter-clockwise seen from the camera
/// (normals towards it).
struct Mesh {
  std::vector<float> vertices;      // 3 per vertex
  std::vector<std::int32_t> faces;  // 3 per face
  std::vector<std::int64_t> pixel;
  std::size_t vertex_count() const { return pixel.size(); }
  std::size_t face_count() const { return faces.size() / 3; }
};

/// Each 2 x 2 cell (a b / c d) with four valid corners gives triangles (a, c, b) and
/// (b, c, d); with three valid corners, the one triangle they form. A triangle with an edge
/// longer than max_edge or across a depth discontinuity is skipped, as is any triangle
/// touching an invalid pixel.
Mesh mesh_from_organized(const float* xyz, const std::uint8_t* valid, int height, int width,
                         const MeshOptions& options = {});

struct MeshCounts {
  std::size_t vertices = 0, faces = 0;
};

/// The same into caller buffers: `vertices` holds up to H * W * 3 floats, `pixel` H * W
/// indices and `faces` up to 6 * (H - 1) * (W - 1) indices (the most a grid can have).
MeshCounts mesh_from_organized(const float* xyz, const std::uint8_t* valid, int height, int width,
                               const MeshOptions& options, float* vertices, std::int64_t* pixel, std::int32_t* faces);

}  // namespace rvc::vision

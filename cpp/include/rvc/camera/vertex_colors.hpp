// Vertex colours of a mesh from photos taken at known poses: each vertex takes its colour
// from the view that sees it most squarely.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rvc/camera/intrinsics.hpp"
#include "rvc/camera/pose.hpp"

namespace rvc::camera {

/// A photo (height x width x 3 bytes, row-major, not owned) with its pinhole intrinsics
/// and world-to-camera pose.
struct ColorView {
  const std::uint8_t* rgb = nullptr;
  int width = 0, height = 0;
  Intrinsics K;
  Pose pose;
};

/// Colours (nv x 3 bytes) of the vertices (nv x 3) of a mesh with faces (nf x 3): for every
/// view, the mesh's own z-buffer (render_mesh) decides which vertices it sees (camera z
/// within 1 % of the buffer at the vertex's pixel); among those views the one whose ray
/// meets the area-weighted vertex normal most squarely gives the colour, read bilinearly.
/// Vertices no view sees are black.
std::vector<std::uint8_t> best_view_colors(const double* vertices, std::size_t vertex_count, const std::int64_t* faces,
                                           std::size_t face_count, const std::vector<ColorView>& views);

}  // namespace rvc::camera

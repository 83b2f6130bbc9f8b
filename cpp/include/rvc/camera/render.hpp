// A CPU rasteriser for triangle meshes with a texture or vertex colours: the ground-truth
// images and depth maps of views taken at known camera poses.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rvc/camera/intrinsics.hpp"
#include "rvc/camera/pose.hpp"

namespace rvc::camera {

struct RenderOptions {
  int width = 640, height = 480;
  int supersample = 3;    ///< s x s samples per pixel, averaged (anti-aliasing); 1 to 8
  double ambient = 0.35;  ///< shade = ambient + (1 - ambient) |cos| of the face to the viewing ray
  double near = 1e-3;     ///< triangles with a vertex closer than this (camera z) are skipped
  std::uint8_t background[3] = {0, 0, 0};
  void validate() const;
};

/// The mesh to draw: `vertices` nv x 3 (world), `faces` nf x 3 vertex indices; either
/// `uv` (nv x 2, texture coordinates in [0, 1], u to the right, v down the texture rows)
/// with `texture` (tex_height x tex_width x 3 bytes, row-major), or `colors` (nv x 3 bytes).
struct MeshView {
  const double* vertices = nullptr;
  std::size_t vertex_count = 0;
  const std::int64_t* faces = nullptr;
  std::size_t face_count = 0;
  const double* uv = nullptr;
  const std::uint8_t* texture = nullptr;
  int tex_width = 0, tex_height = 0;
  const std::uint8_t* colors = nullptr;
  void validate() const;
};

/// Renders the mesh seen from `pose` with intrinsics K (pixel centres at integer
/// coordinates): z-buffered, perspective-correct interpolation, bilinear texture lookup,
/// Lambertian shading with a light at the camera, s x s supersampling. Writes `image`
/// (height x width x 3 bytes) and, when given, `depth` (height x width floats: camera z of
/// the surface at the sample nearest the pixel centre, +inf where no surface).
void render_mesh(const MeshView& mesh, const Intrinsics& K, const Pose& pose, const RenderOptions& options,
                 std::uint8_t* image, float* depth);

}  // namespace rvc::camera

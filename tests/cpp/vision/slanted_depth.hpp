// A test scene shared by the vision tests: a slanted plane's depth image and its camera.
#pragma once

#include <cstddef>
#include <vector>

#include "rvc/vision/cloud.hpp"

namespace rvc::vision::test_scene {

inline const Intrinsics kK{300.0, 310.0, 31.5, 23.5};

/// Depth (H x W floats, metres) of the plane z = 1 + 0.002 u + 0.001 v in pixel coordinates.
inline std::vector<float> slanted_depth(int H, int W) {
  std::vector<float> d(static_cast<std::size_t>(H) * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) d[v * W + u] = 1.0f + 0.002f * u + 0.001f * v;
  return d;
}

}  // namespace rvc::vision::test_scene

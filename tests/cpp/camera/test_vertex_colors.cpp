// Best-view vertex colours: a vertex takes the colour of the pixel it projects to, from the
// view facing it, and a vertex hidden behind another surface takes nothing from that view.
#include <gtest/gtest.h>

#include <vector>

#include "rvc/camera/vertex_colors.hpp"
#include "rvc/error.hpp"

namespace c = rvc::camera;

namespace {

c::Pose identity() {
  c::Pose p;
  p.R.setIdentity();
  p.t.setZero();
  return p;
}

}  // namespace

TEST(VertexColors, ColoursComeFromTheFacingViewAtTheProjectedPixel) {
  // A square at z = 2 facing the camera at the origin; the photo is a horizontal ramp.
  const int W = 64, H = 48;
  std::vector<std::uint8_t> rgb(3 * W * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      for (int k = 0; k < 3; ++k) rgb[3 * (v * W + u) + k] = static_cast<std::uint8_t>(3 * u + k);
  const double V[12] = {-0.5, -0.4, 2, 0.5, -0.4, 2, 0.5, 0.4, 2, -0.5, 0.4, 2};
  const std::int64_t F[6] = {0, 1, 2, 0, 2, 3};
  const c::Intrinsics K{50, 50, 31.5, 23.5};
  const auto colors = c::best_view_colors(V, 4, F, 2, {{rgb.data(), W, H, K, identity()}});
  for (int i = 0; i < 4; ++i) {
    const double u = K.fx * V[3 * i] / V[3 * i + 2] + K.cx;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(colors[3 * i + k], 3 * u + k, 1.0) << i;
  }
}

TEST(VertexColors, HiddenVerticesTakeNothingAndBadFacesThrow) {
  // Two parallel squares; the far one is hidden behind the near one: black.
  const int W = 32, H = 32;
  std::vector<std::uint8_t> rgb(3 * W * H, 200);
  const double V[24] = {-1,   -1,   1, 1,   -1,   1, 1,   1,   1, -1,   1,   1,  // near, covering the view
                        -0.1, -0.1, 3, 0.1, -0.1, 3, 0.1, 0.1, 3, -0.1, 0.1, 3};
  const std::int64_t F[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  const auto colors = c::best_view_colors(V, 8, F, 4, {{rgb.data(), W, H, {20, 20, 15.5, 15.5}, identity()}});
  for (int i = 4; i < 8; ++i) EXPECT_EQ(colors[3 * i], 0) << i;
  const std::int64_t bad[3] = {0, 1, 9};
  EXPECT_THROW(c::best_view_colors(V, 8, bad, 1, {}), rvc::InvalidInput);
}

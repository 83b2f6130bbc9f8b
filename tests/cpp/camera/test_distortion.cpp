// Undistortion: points invert the model; an undistorted image samples the distorted one
// where the model sends each pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rvc/camera/distortion.hpp"
#include "rvc/error.hpp"

namespace c = rvc::camera;

namespace {
const c::Intrinsics kK{90.0, 92.0, 39.5, 29.5};
const c::Distortion kD{-0.2, 0.05, 0.001, -0.002, 0.01};
}  // namespace

TEST(Distortion, UndistortingDistortedPixelsGivesThemBack) {
  std::vector<double> ideal, distorted;
  for (double u = 5; u < 80; u += 7)
    for (double v = 3; v < 60; v += 5) {
      double xd, yd;
      kD.apply((u - kK.cx) / kK.fx, (v - kK.cy) / kK.fy, xd, yd);
      ideal.insert(ideal.end(), {u, v});
      distorted.insert(distorted.end(), {xd * kK.fx + kK.cx, yd * kK.fy + kK.cy});
    }
  std::vector<double> out(distorted.size());
  c::undistort_points(distorted.data(), distorted.size() / 2, kK, kD, out.data());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], ideal[i], 1e-6);
}

TEST(Distortion, ImageSamplesTheDistortedPosition) {
  // A linear ramp I(u, v) = 2u + v is reproduced exactly by bilinear sampling: the
  // undistorted image holds the ramp's value at each pixel's distorted position.
  const int H = 60, W = 80;
  std::vector<std::uint8_t> in(H * W), out(H * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) in[v * W + u] = static_cast<std::uint8_t>((2 * u + v) / 2);
  const c::Distortion D{-0.05, 0.0, 0.0, 0.0, 0.0};
  c::undistort_image(in.data(), H, W, 1, kK, D, out.data());
  int checked = 0;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      double xd, yd;
      D.apply((u - kK.cx) / kK.fx, (v - kK.cy) / kK.fy, xd, yd);
      const double su = xd * kK.fx + kK.cx, sv = yd * kK.fy + kK.cy;
      if (su < 0 || su > W - 1 || sv < 0 || sv > H - 1) {
        EXPECT_EQ(out[v * W + u], 0);
        continue;
      }
      EXPECT_NEAR(out[v * W + u], (2 * su + sv) / 2, 1.01);  // integer ramp and rounding
      ++checked;
    }
  EXPECT_GT(checked, H * W / 2);
  std::vector<std::uint8_t> same(H * W);
  c::undistort_image(in.data(), H, W, 1, kK, c::Distortion{}, same.data());
  EXPECT_EQ(same, in);
}

TEST(Distortion, RejectsBadInput) {
  std::vector<std::uint8_t> img(12), out(12);
  EXPECT_THROW(c::undistort_image(img.data(), 0, 4, 3, kK, kD, out.data()), rvc::InvalidInput);
  EXPECT_THROW(c::undistort_image(img.data(), 2, 2, 5, kK, kD, out.data()), rvc::InvalidInput);
  EXPECT_THROW(c::undistort_image(img.data(), 2, 2, 3, kK, c::Distortion{NAN, 0, 0, 0, 0}, out.data()),
               rvc::InvalidInput);
  double uv[2] = {1, 1};
  EXPECT_THROW(c::undistort_points(uv, 1, c::Intrinsics{0, 1, 0, 0}, kD, uv), rvc::InvalidInput);
}

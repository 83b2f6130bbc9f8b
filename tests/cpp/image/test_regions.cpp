// Connected regions: hole filling and area opening against flood fills, region properties
// against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/image/regions.hpp"

using namespace rvc::image;

TEST(FillHoles, NestedRings) {
  const int S = 61, c = 30;
  std::vector<std::uint8_t> mask(S * S, 0), out(S * S);
  auto ring = [&](double r0, double r1) {
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x) {
        const double d = std::hypot(x - c, y - c);
        if (d >= r0 && d < r1) mask[y * S + x] = 1;
      }
  };
  ring(26, 28);
  ring(16, 18);
  ring(6, 8);
  fill_holes(mask.data(), S, S, out.data());
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x) EXPECT_EQ(out[y * S + x], std::hypot(x - c, y - c) < 28 || mask[y * S + x]);
}

TEST(AreaOpen, KeepsComponentsAtOrAboveThreshold) {
  // Squares of 1, 4, 9, 16, 25 pixels, well apart.
  const int H = 10, W = 40;
  std::vector<std::uint8_t> mask(H * W, 0), out(H * W);
  for (int s = 1; s <= 5; ++s)
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) mask[(y + 1) * W + (s - 1) * 7 + x + 1] = 1;
  for (int threshold : {0, 1, 4, 5, 16, 25, 26}) {
    const int kept = area_open(mask.data(), H, W, threshold, 8, out.data());
    int expected = 0, pixels = 0;
    for (int s = 1; s <= 5; ++s)
      if (s * s >= threshold) ++expected, pixels += s * s;
    EXPECT_EQ(kept, expected) << threshold;
    EXPECT_EQ(std::count(out.begin(), out.end(), 1), pixels) << threshold;
  }
  EXPECT_THROW(area_open(mask.data(), H, W, -1, 8, out.data()), rvc::InvalidInput);
}

TEST(RegionProps, RectangleClosedForm) {
  const int H = 40, W = 50, w = 21, h = 8;
  std::vector<std::int32_t> labels(H * W, 0);
  for (int y = 5; y < 5 + h; ++y)
    for (int x = 10; x < 10 + w; ++x) labels[y * W + x] = 2;
  const RegionProps p = regionprops(labels.data(), H, W);
  ASSERT_EQ(p.count, 2);
  EXPECT_EQ(p.area[0], 0);
  EXPECT_TRUE(std::isnan(p.major_axis[0]));
  EXPECT_EQ(p.area[1], w * h);
  EXPECT_DOUBLE_EQ(p.centroid[1][0], 10 + (w - 1) / 2.0);
  EXPECT_DOUBLE_EQ(p.centroid[1][1], 5 + (h - 1) / 2.0);
  EXPECT_NEAR(p.major_axis[1], 2 * w / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(p.minor_axis[1], 2 * h / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(p.orientation[1], 0);
  EXPECT_EQ(p.convex_area[1], w * h);
  EXPECT_EQ(p.filled_area[1], w * h);
  EXPECT_NEAR(p.perimeter[1], 0.980 * 2 * (w + h - 2) - 4 * 0.091, 1e-12);
  EXPECT_EQ(p.bounding_box[1][0], 9.5);
  EXPECT_EQ(p.bounding_box[1][3], h);
}

TEST(RegionProps, RotatedEllipse) {
  const int S = 160;
  const double a = 50, b = 20;
  for (double angle : {-60.0, -10.0, 35.0, 80.0}) {
    std::vector<std::int32_t> labels(S * S, 0);
    const double t = angle * M_PI / 180;
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x) {
        const double dx = x - 80.2, dy = -(y - 79.7);
        const double u = dx * std::cos(t) + dy * std::sin(t), v = -dx * std::sin(t) + dy * std::cos(t);
        labels[y * S + x] = (u * u) / (a * a) + (v * v) / (b * b) <= 1;
      }
    const RegionProps p = regionprops(labels.data(), S, S);
    EXPECT_NEAR(p.orientation[0], angle, 0.5);
    EXPECT_NEAR(p.major_axis[0], 2 * a, 0.01 * 2 * a);
    EXPECT_NEAR(p.minor_axis[0], 2 * b, 0.01 * 2 * b);
    EXPECT_NEAR(p.area[0], M_PI * a * b, 0.01 * M_PI * a * b);
    EXPECT_NEAR(p.eccentricity[0], std::sqrt(1 - b * b / (a * a)), 0.005);
  }
}

TEST(RegionProps, RejectsNegativeLabels) {
  std::vector<std::int32_t> labels = {0, 1, -2, 1};
  EXPECT_THROW(regionprops(labels.data(), 2, 2), rvc::InvalidInput);
}

TEST(Label, ConnectivityDecidesDiagonalNeighbours) {
  // Two 3 x 3 squares touching at one corner: one component with 8-connectivity, two with 4.
  const int H = 8, W = 8;
  std::vector<std::uint8_t> mask(H * W, 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) mask[(1 + y) * W + 1 + x] = mask[(4 + y) * W + 4 + x] = 1;
  std::vector<std::int32_t> labels(H * W, -1);
  EXPECT_EQ(label(mask.data(), H, W, 8, labels.data()), 1);
  EXPECT_EQ(label(mask.data(), H, W, 4, labels.data()), 2);
  EXPECT_NE(labels[1 * W + 1], labels[4 * W + 4]);
  EXPECT_EQ(labels[0], 0);
  EXPECT_THROW(label(mask.data(), H, W, 6, labels.data()), rvc::InvalidInput);
}

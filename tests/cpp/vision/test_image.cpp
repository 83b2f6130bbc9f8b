// 2D image analysis in C++: morphology against a direct min/max over the disk, hole
// filling and area opening against flood fills, region properties against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/image.hpp"

using namespace rvc::vision;

namespace {

template <class T>
std::vector<T> direct(const std::vector<T>& in, int H, int W, int r, bool erode) {
  std::vector<T> out(in.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool first = true;
      T v{};
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int yy = y + dy, xx = x + dx;
          if (dx * dx + dy * dy > r * r || yy < 0 || yy >= H || xx < 0 || xx >= W) continue;
          const T s = in[yy * W + xx];
          v = first ? s : (erode ? std::min(v, s) : std::max(v, s));
          first = false;
        }
      out[y * W + x] = v;
    }
  return out;
}

template <class T>
void check_against_direct(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, 250);
  const int H = 19, W = 27;
  std::vector<T> in(H * W), out(H * W), tmp(H * W);
  for (T& v : in) v = static_cast<T>(value(rng));
  for (int r : {1, 2, 3, 6, 12}) {
    morphology(in.data(), H, W, MorphOp::erode, r, out.data());
    EXPECT_EQ(out, direct(in, H, W, r, true)) << "erode r=" << r;
    morphology(in.data(), H, W, MorphOp::dilate, r, out.data());
    EXPECT_EQ(out, direct(in, H, W, r, false)) << "dilate r=" << r;
    morphology(in.data(), H, W, MorphOp::open, r, out.data());
    EXPECT_EQ(out, direct(direct(in, H, W, r, true), H, W, r, false)) << "open r=" << r;
    morphology(in.data(), H, W, MorphOp::tophat, r, tmp.data());
    for (int i = 0; i < H * W; ++i) ASSERT_EQ(tmp[i], static_cast<T>(in[i] - out[i]));
  }
}

}  // namespace

TEST(Morphology, MatchesDirectImplementation) {
  check_against_direct<std::uint8_t>(1);
  check_against_direct<std::uint16_t>(2);
  check_against_direct<float>(3);
  check_against_direct<double>(4);
}

TEST(Morphology, DiskIsExact) {
  for (int r : {1, 3, 10}) {
    const auto k = disk(r);
    int n = 0;
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x) {
        const bool in = x * x + y * y <= r * r;
        EXPECT_EQ(k[(y + r) * (2 * r + 1) + x + r], in);
        n += in;
      }
    // A single bright pixel dilated is the disk itself.
    const int S = 2 * r + 5;
    std::vector<std::uint8_t> img(S * S, 0), out(S * S);
    img[(S / 2) * S + S / 2] = 1;
    morphology(img.data(), S, S, MorphOp::dilate, r, out.data());
    EXPECT_EQ(std::count(out.begin(), out.end(), 1), n);
  }
}

TEST(Morphology, RejectsBadInput) {
  std::vector<std::uint8_t> img(4, 0), out(4);
  EXPECT_THROW(morphology(img.data(), 2, 2, MorphOp::open, 0, out.data()), rvc::InvalidInput);
  EXPECT_THROW(morphology(img.data(), 0, 2, MorphOp::open, 1, out.data()), rvc::InvalidInput);
  EXPECT_THROW(disk(-1), rvc::InvalidInput);
  EXPECT_THROW(otsu_threshold(img.data(), 0), rvc::InvalidInput);
  const float bad[2] = {0.0f, NAN};
  EXPECT_THROW(otsu_threshold(bad, 2), rvc::InvalidInput);
}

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

TEST(Otsu, SeparatesTwoLevels) {
  std::vector<std::uint8_t> img(100);
  for (int i = 0; i < 100; ++i) img[i] = i < 70 ? 40 + i % 5 : 200 + i % 7;
  const double t = otsu_threshold(img.data(), img.size());
  EXPECT_GE(t, 44);
  EXPECT_LT(t, 200);
  EXPECT_EQ(otsu_threshold(img.data(), 1), 40.0);  // constant image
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

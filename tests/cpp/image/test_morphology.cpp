// Morphology against a direct min/max over the disk; Otsu's threshold on two levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/image/morphology.hpp"

using namespace rvc::image;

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

TEST(Otsu, SeparatesTwoLevels) {
  std::vector<std::uint8_t> img(100);
  for (int i = 0; i < 100; ++i) img[i] = i < 70 ? 40 + i % 5 : 200 + i % 7;
  const double t = otsu_threshold(img.data(), img.size());
  EXPECT_GE(t, 44);
  EXPECT_LT(t, 200);
  EXPECT_EQ(otsu_threshold(img.data(), 1), 40.0);  // constant image
}

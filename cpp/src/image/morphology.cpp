// Morphology with an exact disk and Otsu thresholds, without OpenCV.
//
// A disk is a stack of horizontal spans: row dy of the disk of radius r covers
// |dx| <= w(dy) = floor(sqrt(r^2 - dy^2)). The erosion of the image is then
//   out(y) = min over dy of  hmin_{w(dy)}(row y + dy),
// where hmin_k is the horizontal running minimum over a window of half-width k. For each
// source row the windows k = 0..r are built incrementally (hmin_k = min(hmin_{k-1},
// row shifted by -k, row shifted by +k)) and each is folded into the output rows that use
// it. That is r + (2r + 1) contiguous, vectorised min passes per row: about 3r + 1 per
// pixel instead of the disk's ~pi r^2 (OpenCV's cost for a non-rectangular kernel).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "../clones.hpp"
#include "rvc/error.hpp"
#include "rvc/image/morphology.hpp"

namespace rvc::image {

namespace {

// NOLINTBEGIN(bugprone-macro-parentheses): the macro arguments are types and names.
// dst = op(dst, a) and dst = op(dst, op(a, b)), one non-template function per type and
// operation so that RVC_CLONES can give each an AVX2 variant.
#define RVC_MORPH_KERNELS(T, NAME, EXPR)                                                       \
  RVC_CLONES void NAME(T* __restrict d, const T* __restrict a, int n) {                        \
    for (int i = 0; i < n; ++i) {                                                              \
      const T x = d[i], y = a[i];                                                              \
      d[i] = EXPR;                                                                             \
    }                                                                                          \
  }                                                                                            \
  RVC_CLONES void NAME(T* __restrict d, const T* __restrict a, const T* __restrict b, int n) { \
    for (int i = 0; i < n; ++i) {                                                              \
      T x = d[i], y = a[i];                                                                    \
      x = EXPR;                                                                                \
      y = b[i];                                                                                \
      d[i] = EXPR;                                                                             \
    }                                                                                          \
  }

RVC_MORPH_KERNELS(std::uint8_t, fold_min, (y < x ? y : x))
RVC_MORPH_KERNELS(std::uint8_t, fold_max, (y > x ? y : x))
RVC_MORPH_KERNELS(std::uint16_t, fold_min, (y < x ? y : x))
RVC_MORPH_KERNELS(std::uint16_t, fold_max, (y > x ? y : x))
RVC_MORPH_KERNELS(float, fold_min, (y < x ? y : x))
RVC_MORPH_KERNELS(float, fold_max, (y > x ? y : x))
RVC_MORPH_KERNELS(double, fold_min, (y < x ? y : x))
RVC_MORPH_KERNELS(double, fold_max, (y > x ? y : x))
// NOLINTEND(bugprone-macro-parentheses)
#undef RVC_MORPH_KERNELS

template <class T>
constexpr T lowest() {
  if constexpr (std::is_floating_point_v<T>) return -std::numeric_limits<T>::infinity();
  return std::numeric_limits<T>::lowest();
}

template <class T>
constexpr T highest() {
  if constexpr (std::is_floating_point_v<T>) return std::numeric_limits<T>::infinity();
  return std::numeric_limits<T>::max();
}

// Half-widths of the disk's rows: w[d] = largest k with k^2 + d^2 <= r^2, d = 0..r.
std::vector<int> half_widths(int r) {
  std::vector<int> w(r + 1);
  for (int d = 0; d <= r; ++d) {
    int k = static_cast<int>(std::sqrt(static_cast<double>(r) * r - static_cast<double>(d) * d));
    while (k * k + d * d > r * r) --k;
    while ((k + 1) * (k + 1) + d * d <= r * r) ++k;
    w[d] = k;
  }
  return w;
}

// Erosion (Min) or dilation with the disk; pixels outside the image are the identity.
template <bool Min, class T>
void flat_disk(const T* in, int height, int width, int r, T* out) {
  const T id = Min ? highest<T>() : lowest<T>();
  const std::vector<int> w = half_widths(r);
  // rows_of[k]: the d with w[d] == k form the contiguous range [first[k], last[k]].
  std::vector<int> first(r + 1, -1), last(r + 1, -2);
  for (int d = 0; d <= r; ++d) {
    if (first[w[d]] < 0) first[w[d]] = d;
    last[w[d]] = d;
  }
  const std::size_t W = static_cast<std::size_t>(width);
  std::vector<T> padded(W + 2 * static_cast<std::size_t>(r), id), window(W);
  std::fill(out, out + W * static_cast<std::size_t>(height), id);
  auto fold = [&](T* d, const T* a) {
    if constexpr (Min)
      fold_min(d, a, width);
    else
      fold_max(d, a, width);
  };
  for (int s = 0; s < height; ++s) {
    const T* row = in + W * static_cast<std::size_t>(s);
    std::copy(row, row + W, padded.begin() + r);
    std::copy(row, row + W, window.begin());
    for (int k = 0; k <= r; ++k) {
      if (k > 0) {
        if constexpr (Min)
          fold_min(window.data(), padded.data() + r - k, padded.data() + r + k, width);
        else
          fold_max(window.data(), padded.data() + r - k, padded.data() + r + k, width);
      }
      for (int d = first[k]; d <= last[k] && d >= 0; ++d) {
        if (s - d >= 0) fold(out + W * static_cast<std::size_t>(s - d), window.data());
        if (d > 0 && s + d < height) fold(out + W * static_cast<std::size_t>(s + d), window.data());
      }
    }
  }
}

}  // namespace

std::vector<std::uint8_t> disk(int radius) {
  if (radius < 0) throw InvalidInput(str("disk radius must be >= 0, got ", radius));
  const int n = 2 * radius + 1;
  std::vector<std::uint8_t> k(static_cast<std::size_t>(n) * n, 0);
  for (int y = -radius; y <= radius; ++y)
    for (int x = -radius; x <= radius; ++x)
      k[static_cast<std::size_t>(y + radius) * n + (x + radius)] = x * x + y * y <= radius * radius;
  return k;
}

template <class T>
void morphology(const T* in, int height, int width, MorphOp op, int radius, T* out) {
  if (height <= 0 || width <= 0) throw InvalidInput(str("image must not be empty, got ", height, " x ", width));
  if (radius < 1) throw InvalidInput(str("structuring-element radius must be >= 1, got ", radius));
  const std::size_t n = static_cast<std::size_t>(height) * width;
  std::vector<T> tmp;
  switch (op) {
    case MorphOp::erode:
      flat_disk<true>(in, height, width, radius, out);
      return;
    case MorphOp::dilate:
      flat_disk<false>(in, height, width, radius, out);
      return;
    default:
      break;
  }
  tmp.resize(n);
  const bool opening = op == MorphOp::open || op == MorphOp::tophat;
  if (opening) {
    flat_disk<true>(in, height, width, radius, tmp.data());
    flat_disk<false>(tmp.data(), height, width, radius, out);
  } else {
    flat_disk<false>(in, height, width, radius, tmp.data());
    flat_disk<true>(tmp.data(), height, width, radius, out);
  }
  // open(in) <= in <= close(in) pointwise, so the differences do not wrap.
  if (op == MorphOp::tophat)
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(in[i] - out[i]);
  else if (op == MorphOp::bottomhat)
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(out[i] - in[i]);
}

template <class T>
double otsu_threshold(const T* image, std::size_t count) {
  if (count == 0) throw InvalidInput("otsu_threshold: the image is empty");
  T lo = image[0], hi = image[0];
  for (std::size_t i = 0; i < count; ++i) {
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(image[i])) throw InvalidInput(str("otsu_threshold: pixel ", i, " is ", image[i]));
    }
    lo = std::min(lo, image[i]);
    hi = std::max(hi, image[i]);
  }
  if (lo == hi) return static_cast<double>(lo);
  // Bins and the value each one stands for.
  std::vector<double> hist;
  double step = 1;
  if constexpr (std::is_integral_v<T>) {
    hist.assign(static_cast<std::size_t>(hi - lo) + 1, 0.0);
    for (std::size_t i = 0; i < count; ++i) hist[static_cast<std::size_t>(image[i] - lo)] += 1;
  } else {
    const int bins = 256;
    hist.assign(bins, 0.0);
    step = (static_cast<double>(hi) - lo) / bins;
    for (std::size_t i = 0; i < count; ++i) {
      const int b = std::min(bins - 1, static_cast<int>((image[i] - static_cast<double>(lo)) / step));
      hist[static_cast<std::size_t>(b)] += 1;
    }
  }
  const double first = std::is_integral_v<T> ? static_cast<double>(lo) : lo + 0.5 * step;
  double total = 0, total_sum = 0;
  for (std::size_t b = 0; b < hist.size(); ++b) {
    total += hist[b];
    total_sum += hist[b] * (first + step * static_cast<double>(b));
  }
  double w0 = 0, s0 = 0, best = -1;
  std::size_t best_bin = 0;
  for (std::size_t b = 0; b + 1 < hist.size(); ++b) {
    w0 += hist[b];
    s0 += hist[b] * (first + step * static_cast<double>(b));
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double d = s0 / w0 - (total_sum - s0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) {
      best = between;
      best_bin = b;
    }
  }
  return first + step * static_cast<double>(best_bin);
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type.
#define RVC_INSTANTIATE(T)                                           \
  template void morphology<T>(const T*, int, int, MorphOp, int, T*); \
  template double otsu_threshold<T>(const T*, std::size_t);
RVC_INSTANTIATE(std::uint8_t)
RVC_INSTANTIATE(std::uint16_t)
RVC_INSTANTIATE(float)
RVC_INSTANTIATE(double)
#undef RVC_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace rvc::image

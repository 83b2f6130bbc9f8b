// Helpers shared by the RANSAC estimators: reproducible index draws and the adaptive
// number of iterations.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>

namespace rvc::detail {

// Uniform index in [0, n) from a 64-bit generator (Lemire's multiply-shift; the same
// sequence on every platform, unlike std::uniform_int_distribution).
__extension__ typedef unsigned __int128 uint128;
inline std::size_t draw(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>((static_cast<uint128>(rng()) * n) >> 64);
}

/// Hypotheses needed so that an all-inlier sample of `sample` points has been drawn with
/// `probability`, given `inliers` of `n` points agree with the best one; at most `cap`.
inline int adaptive_iterations(std::size_t inliers, std::size_t n, int sample, double probability, int cap) {
  const double w = static_cast<double>(inliers) / static_cast<double>(n);
  const double all = std::pow(w, sample);
  if (all >= 1.0) return 1;
  if (all <= 0.0) return cap;
  const double k = std::log(1.0 - probability) / std::log(1.0 - all);
  return static_cast<int>(std::min<double>(cap, std::ceil(k)));
}

}  // namespace rvc::detail

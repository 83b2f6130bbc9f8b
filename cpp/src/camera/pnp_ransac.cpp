// RANSAC around Fiore's linear pose, with local re-estimation and refinement.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../ransac_support.hpp"
#include "pose_support.hpp"
#include "rvc/camera/pose.hpp"
#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

using rvc::detail::adaptive_iterations;
using rvc::detail::draw;

struct Score {
  double cost = HUGE_VAL;  // MSAC: sum of min(e^2, threshold^2)
  std::size_t count = 0;
};

Score score(const std::vector<double>& errors, double threshold) {
  Score s{0.0, 0};
  const double t2 = threshold * threshold;
  for (double e : errors) {
    if (e <= threshold) {
      s.cost += e * e;
      ++s.count;
    } else {
      s.cost += t2;
    }
  }
  return s;
}

std::vector<std::int64_t> select(const std::vector<double>& errors, double threshold) {
  std::vector<std::int64_t> in;
  for (std::size_t i = 0; i < errors.size(); ++i)
    if (errors[i] <= threshold) in.push_back(static_cast<std::int64_t>(i));
  return in;
}

void gather(const double* X, const double* x, const std::vector<std::int64_t>& idx, std::vector<double>& Xs,
            std::vector<double>& xs) {
  Xs.resize(3 * idx.size());
  xs.resize(2 * idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const auto i = static_cast<std::size_t>(idx[k]);
    std::copy(X + 3 * i, X + 3 * i + 3, Xs.begin() + 3 * k);
    std::copy(x + 2 * i, x + 2 * i + 2, xs.begin() + 2 * k);
  }
}

}  // namespace

void PnpRansacOptions::validate() const {
  if (!(threshold_px > 0.0) || !std::isfinite(threshold_px))
    throw InvalidInput(str("threshold_px=", threshold_px, " must be finite and positive"));
  if (max_iterations < 1) throw InvalidInput(str("max_iterations=", max_iterations, " must be at least 1"));
  if (!(probability > 0.0 && probability < 1.0))
    throw InvalidInput(str("probability=", probability, " must lie in (0, 1)"));
  if (sample_size != 0 && sample_size < 4)
    throw InvalidInput(str("sample_size=", sample_size, " must be 0 (the minimum) or at least 4"));
}

PnpRansacResult pnp_ransac(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                           const PnpRansacOptions& o) {
  K.validate();
  o.validate();
  detail::check_correspondences(points3d, points2d, n);
  const bool planar = coplanar(points3d, n);
  const std::size_t minimum = planar ? 4 : 6;
  const std::size_t s = o.sample_size > 0 ? static_cast<std::size_t>(o.sample_size) : minimum;
  if (s < minimum)
    throw InvalidInput(str("sample_size=", s, " is below the minimum ", minimum, " for a ",
                           planar ? "coplanar" : "non-coplanar", " model"));
  if (n < s) throw InvalidInput(str("RANSAC with samples of ", s, " points needs at least that many, got n=", n));

  std::mt19937_64 rng(o.seed);
  std::vector<std::int64_t> sample(s);
  std::vector<double> Xs, xs, errors(n);
  PnpRansacResult out;
  Score best;
  bool found = false;
  // Fiore on the inliers of `pose`, re-selected, while the score improves.
  auto local_optimisation = [&](Pose& pose, Score& score_of_pose) {
    for (int round = 0; round < 10; ++round) {
      reprojection_errors(points3d, points2d, n, K, pose, errors.data());
      const std::vector<std::int64_t> in = select(errors, o.threshold_px);
      if (in.size() < std::max<std::size_t>(s, 8)) return;
      gather(points3d, points2d, in, Xs, xs);
      Pose p;
      try {
        p = pnp_fiore(Xs.data(), xs.data(), in.size(), K);
      } catch (const InvalidInput&) {
        return;
      }
      reprojection_errors(points3d, points2d, n, K, p, errors.data());
      const Score sc = score(errors, o.threshold_px);
      if (!(sc.cost < score_of_pose.cost)) return;
      score_of_pose = sc;
      pose = p;
    }
  };
  long long needed = o.max_iterations;
  while (out.iterations < needed && out.iterations < o.max_iterations) {
    ++out.iterations;
    for (std::size_t k = 0; k < s; ++k) {  // s distinct indices
      std::int64_t i;
      do i = static_cast<std::int64_t>(draw(rng, n));
      while (std::find(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(k), i) !=
             sample.begin() + static_cast<std::ptrdiff_t>(k));
      sample[k] = i;
    }
    gather(points3d, points2d, sample, Xs, xs);
    Pose hypothesis;
    try {
      hypothesis = pnp_fiore(Xs.data(), xs.data(), s, K);
    } catch (const InvalidInput&) {
      continue;  // a degenerate sample (collinear, or not coplanar enough for 4 points)
    }
    reprojection_errors(points3d, points2d, n, K, hypothesis, errors.data());
    const Score sc = score(errors, o.threshold_px);
    if (sc.cost < best.cost) {
      best = sc;
      out.pose = hypothesis;
      found = true;
      // A minimal sample's pose is noisy: re-estimate it from its inliers (LO-RANSAC), so
      // that the inlier ratio behind the stopping rule is not underestimated.
      local_optimisation(out.pose, best);
      needed = adaptive_iterations(best.count, n, static_cast<int>(s), o.probability, o.max_iterations);
    }
  }
  if (!found) {
    out.pose = pnp_fiore(points3d, points2d, n, K);  // every sample degenerate: use all points
    reprojection_errors(points3d, points2d, n, K, out.pose, errors.data());
    best = score(errors, o.threshold_px);
    local_optimisation(out.pose, best);
  }
  reprojection_errors(points3d, points2d, n, K, out.pose, errors.data());
  out.inliers = select(errors, o.threshold_px);
  if (o.refine && out.inliers.size() >= 3) {
    for (int round = 0; round < 3; ++round) {
      gather(points3d, points2d, out.inliers, Xs, xs);
      const Refinement r = refine_pose(Xs.data(), xs.data(), out.inliers.size(), K, out.pose);
      reprojection_errors(points3d, points2d, n, K, r.pose, errors.data());
      std::vector<std::int64_t> in = select(errors, o.threshold_px);
      if (in.size() < 3) break;
      out.pose = r.pose;
      const bool same = in == out.inliers;
      out.inliers = std::move(in);
      if (same) break;
    }
  }
  reprojection_errors(points3d, points2d, n, K, out.pose, errors.data());
  out.inliers = select(errors, o.threshold_px);
  double sum = 0.0;
  for (auto i : out.inliers) sum += errors[static_cast<std::size_t>(i)] * errors[static_cast<std::size_t>(i)];
  out.rms_px = out.inliers.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(out.inliers.size()));
  return out;
}

}  // namespace rvc::camera

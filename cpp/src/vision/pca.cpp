#include "rvc/vision/pca.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include "../clones.hpp"
#include "rvc/error.hpp"

namespace rvc::vision {

Eigen::Matrix4d Frame::transform() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = axes;
  T.topRightCorner<3, 1>() = centroid;
  return T;
}

namespace {

// Raw first and second moments about the shift s of points [i0, i1); `bad` is NaN when a
// coordinate is not finite. Blocks of kLanes points are transposed into lanes so the nine
// sums vectorise and stay in registers.
struct Moments {
  double m1[3] = {0, 0, 0};
  double m2[6] = {0, 0, 0, 0, 0, 0};  // xx xy xz yy yz zz
  double bad = 0;

  void add(const Moments& o) {
    for (int k = 0; k < 3; ++k) m1[k] += o.m1[k];
    for (int k = 0; k < 6; ++k) m2[k] += o.m2[k];
    bad += o.bad;
  }
};

constexpr int kLanes = 4;

// The points are read as a flat stream f of 3n doubles, 12 (four points) at a time: with
// k the position in the block, f[k] is coordinate k % 3, f[k] f[k + 1] is xy (k % 3 = 0) or
// yz (k % 3 = 1), and f[k] f[k + 2] is xz (k % 3 = 0); the other lanes are discarded. No
// transposition, and the 48 lanes of accumulators fit in the vector registers.
typedef double Lanes __attribute__((vector_size(32)));

inline Lanes load4(const double* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);  // an unaligned vector load
  return v;
}

RVC_CLONES Moments accumulate(const double* p, std::size_t i0, std::size_t i1, const double* s) {
  constexpr int B = 3 * kLanes;
  static_assert(kLanes == 4, "the lanes are 4-wide vectors");
  double sh[B + 2];
  for (int k = 0; k < B + 2; ++k) sh[k] = s[k % 3];
  // The shift under lanes k, k + 1, k + 2 of each of the block's three vectors.
  Lanes s0[3], s1[3], s2[3];
  for (int j = 0; j < 3; ++j) s0[j] = load4(sh + 4 * j), s1[j] = load4(sh + 4 * j + 1), s2[j] = load4(sh + 4 * j + 2);
  Lanes v1[3], v2[3], v3[3], v4[3];
  for (int j = 0; j < 3; ++j) v1[j] = v2[j] = v3[j] = v4[j] = Lanes{0.0, 0.0, 0.0, 0.0};
  std::size_t i = i0;
  // f[k + 1], f[k + 2] of the block's last lanes belong to the next point: stop a block early.
  for (; i + kLanes + 1 <= i1; i += kLanes) {
    const double* f = p + 3 * i;
    for (int j = 0; j < 3; ++j) {
      const Lanes d = load4(f + 4 * j) - s0[j], d1 = load4(f + 4 * j + 1) - s1[j], d2 = load4(f + 4 * j + 2) - s2[j];
      v1[j] += d;
      v2[j] += d * d;
      v3[j] += d * d1;
      v4[j] += d * d2;
    }
  }
  double a1[B], a2[B], a3[B], a4[B];
  for (int j = 0; j < 3; ++j)
    for (int l = 0; l < 4; ++l)
      a1[4 * j + l] = v1[j][l], a2[4 * j + l] = v2[j][l], a3[4 * j + l] = v3[j][l], a4[4 * j + l] = v4[j][l];
  Moments m;
  for (int k = 0; k < B; ++k) {
    const int c = k % 3;
    m.m1[c] += a1[k];
    m.m2[c == 0 ? 0 : c == 1 ? 3 : 5] += a2[k];
    if (c == 0) m.m2[1] += a3[k], m.m2[2] += a4[k];
    if (c == 1) m.m2[4] += a3[k];
  }
  for (; i < i1; ++i) {
    const double x = p[3 * i] - s[0], y = p[3 * i + 1] - s[1], z = p[3 * i + 2] - s[2];
    m.m1[0] += x, m.m1[1] += y, m.m1[2] += z;
    m.m2[0] += x * x, m.m2[1] += x * y, m.m2[2] += x * z, m.m2[3] += y * y, m.m2[4] += y * z, m.m2[5] += z * z;
  }
  // A NaN or infinite coordinate makes a first or second moment NaN (inf - inf or inf * 0 at worst).
  double bad = 0;
  for (double v : m.m1) bad += v * 0.0;
  for (double v : m.m2) bad += v * 0.0;
  m.bad = bad;
  return m;
}

// Third central moments along two unit axes e0, e1 about the centroid c, over [i0, i1).
RVC_CLONES void cubes(const double* p, std::size_t i0, std::size_t i1, const double* c, const double* e0,
                      const double* e1, double* out) {
  double a0[kLanes] = {}, a1[kLanes] = {};
  std::size_t i = i0;
  for (; i + kLanes <= i1; i += kLanes) {
    for (int j = 0; j < kLanes; ++j) {
      const double x = p[3 * (i + j)] - c[0], y = p[3 * (i + j) + 1] - c[1], z = p[3 * (i + j) + 2] - c[2];
      const double u = x * e0[0] + y * e0[1] + z * e0[2];
      const double w = x * e1[0] + y * e1[1] + z * e1[2];
      a0[j] += u * u * u;
      a1[j] += w * w * w;
    }
  }
  double s0 = 0, s1 = 0;
  for (int j = 0; j < kLanes; ++j) s0 += a0[j], s1 += a1[j];
  for (; i < i1; ++i) {
    const double x = p[3 * i] - c[0], y = p[3 * i + 1] - c[1], z = p[3 * i + 2] - c[2];
    const double u = x * e0[0] + y * e0[1] + z * e0[2];
    const double w = x * e1[0] + y * e1[1] + z * e1[2];
    s0 += u * u * u;
    s1 += w * w * w;
  }
  out[0] = s0, out[1] = s1;
}

constexpr std::size_t kThreaded = 200000;  // below: one thread

}  // namespace

Frame canonical_frame(const double* p, std::size_t n) {
  if (n < 3) throw InvalidInput(str("canonical_frame needs at least 3 points, got ", n));
  // Shift: the mean of at most 4096 evenly strided points.
  double s[3] = {0, 0, 0};
  const std::size_t step = std::max<std::size_t>(1, n / 4096);
  std::size_t taken = 0;
  for (std::size_t i = 0; i < n; i += step, ++taken)
    for (int k = 0; k < 3; ++k) s[k] += p[3 * i + k];
  for (double& v : s) v /= static_cast<double>(taken);
  if (!std::isfinite(s[0] + s[1] + s[2])) {
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(p[3 * i + k]))
          throw InvalidInput(
              str("point ", i, " is not finite (", p[3 * i], ", ", p[3 * i + 1], ", ", p[3 * i + 2], ")"));
  }

  Moments m;
  if (n >= kThreaded) {
    Moments second;
    std::thread worker([&] { second = accumulate(p, n / 2, n, s); });
    m = accumulate(p, 0, n / 2, s);
    worker.join();
    m.add(second);
  } else {
    m = accumulate(p, 0, n, s);
  }
  if (std::isnan(m.bad)) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(p[3 * i] + p[3 * i + 1] + p[3 * i + 2]))
        throw InvalidInput(str("point ", i, " is not finite (", p[3 * i], ", ", p[3 * i + 1], ", ", p[3 * i + 2], ")"));
    throw InvalidInput("the points' second moments overflow a double: coordinates too large (beyond 1e150)");
  }

  const double inv = 1.0 / static_cast<double>(n);
  const Eigen::Vector3d mu(m.m1[0] * inv, m.m1[1] * inv, m.m1[2] * inv);  // mean - s
  Eigen::Matrix3d S;                                                      // raw second moments about s, / n
  S << m.m2[0], m.m2[1], m.m2[2], m.m2[1], m.m2[3], m.m2[4], m.m2[2], m.m2[4], m.m2[5];
  S *= inv;
  Frame f;
  f.centroid = Eigen::Vector3d(s[0], s[1], s[2]) + mu;
  f.covariance = S - mu * mu.transpose();

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(f.covariance);
  if (eig.info() != Eigen::Success) throw Error("canonical_frame: eigen decomposition failed");
  // Eigen sorts increasing; we want decreasing.
  for (int k = 0; k < 3; ++k) {
    f.eigenvalues[k] = eig.eigenvalues()[2 - k];
    f.axes.col(k) = eig.eigenvectors().col(2 - k);
  }
  const double scale = f.eigenvalues[0];
  if (!(scale > 0) || !(f.eigenvalues[1] > 1e-14 * scale))
    throw InvalidInput(str("the points span less than a plane (covariance eigenvalues ", f.eigenvalues[0], ", ",
                           f.eigenvalues[1], ", ", f.eigenvalues[2], ")"));

  // Third central moments along the first two axes: a second pass (the data is cache-warm).
  const Eigen::Vector3d e0 = f.axes.col(0), e1 = f.axes.col(1);
  double t3[2];
  if (n >= kThreaded) {
    double second[2];
    std::thread worker([&] { cubes(p, n / 2, n, f.centroid.data(), e0.data(), e1.data(), second); });
    cubes(p, 0, n / 2, f.centroid.data(), e0.data(), e1.data(), t3);
    worker.join();
    t3[0] += second[0], t3[1] += second[1];
  } else {
    cubes(p, 0, n, f.centroid.data(), e0.data(), e1.data(), t3);
  }
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d e = f.axes.col(a);
    const double t = t3[a] * inv;
    f.skewness[a] = t;
    const double sd = std::sqrt(f.eigenvalues[a]);
    double sign = t;
    if (!(std::fabs(t) > 1e-9 * sd * sd * sd)) {
      // Symmetric along this axis: the farthest point decides.
      double best = -1, at = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double proj = (p[3 * i] - f.centroid[0]) * e[0] + (p[3 * i + 1] - f.centroid[1]) * e[1] +
                            (p[3 * i + 2] - f.centroid[2]) * e[2];
        if (std::fabs(proj) > best) best = std::fabs(proj), at = proj;
      }
      sign = at;
    }
    if (sign < 0) {
      f.axes.col(a) = -e;
      f.skewness[a] = -t;
    }
  }
  f.axes.col(2) = f.axes.col(0).cross(f.axes.col(1));
  return f;
}

}  // namespace rvc::vision

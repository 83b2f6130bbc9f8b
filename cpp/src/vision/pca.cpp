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
  double m3[10] = {};                 // xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz
  double bad = 0;

  void add(const Moments& o) {
    for (int k = 0; k < 3; ++k) m1[k] += o.m1[k];
    for (int k = 0; k < 6; ++k) m2[k] += o.m2[k];
    for (int k = 0; k < 10; ++k) m3[k] += o.m3[k];
    bad += o.bad;
  }
};

constexpr int kLanes = 4;

// The points are read as a flat stream f of 3n doubles, 12 (four points) at a time: with
// k the position in the block, f[k] is coordinate k % 3, f[k] f[k + 1] is xy (k % 3 = 0) or
// yz (k % 3 = 1), and f[k] f[k + 2] is xz (k % 3 = 0); the other lanes are discarded. No
// transposition, and the 48 lanes of accumulators fit in the vector registers.
// Blocks of kBlock points are moved to three coordinate arrays about the shift (in L1),
// then the 19 sums run over them kLanes points at a time into lane accumulators (19
// vectors), which the compiler keeps in registers.
constexpr int kBlock = 256;

RVC_CLONES Moments accumulate(const double* p, std::size_t i0, std::size_t i1, const double* s) {
  double acc[19][kLanes] = {};
  alignas(64) double X[kBlock], Y[kBlock], Z[kBlock];
  std::size_t i = i0;
  for (; i + kBlock <= i1; i += kBlock) {
    const double* f = p + 3 * i;
    for (int j = 0; j < kBlock; ++j) {
      X[j] = f[3 * j] - s[0];
      Y[j] = f[3 * j + 1] - s[1];
      Z[j] = f[3 * j + 2] - s[2];
    }
    for (int j = 0; j < kBlock; j += kLanes) {
      for (int l = 0; l < kLanes; ++l) {
        const double x = X[j + l], y = Y[j + l], z = Z[j + l];
        const double xx = x * x, yy = y * y, zz = z * z;
        acc[0][l] += x, acc[1][l] += y, acc[2][l] += z;
        acc[3][l] += xx, acc[4][l] += x * y, acc[5][l] += x * z;
        acc[6][l] += yy, acc[7][l] += y * z, acc[8][l] += zz;
        acc[9][l] += xx * x, acc[10][l] += xx * y, acc[11][l] += xx * z;
        acc[12][l] += x * yy, acc[13][l] += x * y * z, acc[14][l] += x * zz;
        acc[15][l] += yy * y, acc[16][l] += yy * z, acc[17][l] += y * zz;
        acc[18][l] += zz * z;
      }
    }
  }
  double sum[19];
  for (int q = 0; q < 19; ++q) {
    sum[q] = 0.0;
    for (int l = 0; l < kLanes; ++l) sum[q] += acc[q][l];
  }
  for (; i < i1; ++i) {
    const double x = p[3 * i] - s[0], y = p[3 * i + 1] - s[1], z = p[3 * i + 2] - s[2];
    const double v[19] = {x,         y,         z,         x * x,     x * y,     x * z,     y * y,
                          y * z,     z * z,     x * x * x, x * x * y, x * x * z, x * y * y, x * y * z,
                          x * z * z, y * y * y, y * y * z, y * z * z, z * z * z};
    for (int q = 0; q < 19; ++q) sum[q] += v[q];
  }
  Moments m;
  for (int k = 0; k < 3; ++k) m.m1[k] = sum[k];
  for (int k = 0; k < 6; ++k) m.m2[k] = sum[3 + k];
  for (int k = 0; k < 10; ++k) m.m3[k] = sum[9 + k];
  // A NaN or infinite coordinate makes a first or second moment NaN (inf - inf or inf * 0 at worst).
  double bad = 0;
  for (double v : m.m1) bad += v * 0.0;
  for (double v : m.m2) bad += v * 0.0;
  m.bad = bad;
  return m;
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

  // Third central moments along the first two axes, from the same pass's raw third
  // moments about s: with x = e . (p - s) and m = E[x] = e . mu,
  // E[(x - m)^3] = E[x^3] - 3 m E[x^2] + 2 m^3. (s lies within the cloud, so m is small
  // against the spread and nothing cancels.)
  double t3[2];
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d e = f.axes.col(a);
    const double x = e[0], y = e[1], z = e[2];
    const double* c = m.m3;
    const double ex3 =
        (c[0] * x * x * x + 3 * c[1] * x * x * y + 3 * c[2] * x * x * z + 3 * c[3] * x * y * y + 6 * c[4] * x * y * z +
         3 * c[5] * x * z * z + c[6] * y * y * y + 3 * c[7] * y * y * z + 3 * c[8] * y * z * z + c[9] * z * z * z) *
        inv;
    const double mm = e.dot(mu), ex2 = e.dot(S * e);
    t3[a] = (ex3 - 3 * mm * ex2 + 2 * mm * mm * mm) * static_cast<double>(n);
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

#include "rvc/vision/pca.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include "rvc/error.hpp"

namespace rvc::vision {

Eigen::Matrix4d Frame::transform() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = axes;
  T.topRightCorner<3, 1>() = centroid;
  return T;
}

namespace {

// Raw moments about the shift s of points [i0, i1): count, first (3), second (6) and third
// (10) order sums; `bad` counts non-finite points.
struct Moments {
  double m1[3] = {0, 0, 0};
  double m2[6] = {0, 0, 0, 0, 0, 0};      // xx xy xz yy yz zz
  double m3[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz
  std::size_t bad = 0;

  void add(const Moments& o) {
    for (int k = 0; k < 3; ++k) m1[k] += o.m1[k];
    for (int k = 0; k < 6; ++k) m2[k] += o.m2[k];
    for (int k = 0; k < 10; ++k) m3[k] += o.m3[k];
    bad += o.bad;
  }
};

Moments accumulate(const double* p, std::size_t i0, std::size_t i1, const double* s) {
  Moments m;
  double a1[3] = {0, 0, 0}, a2[6] = {0, 0, 0, 0, 0, 0}, a3[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t bad = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double x = p[3 * i] - s[0], y = p[3 * i + 1] - s[1], z = p[3 * i + 2] - s[2];
    bad += !std::isfinite(x + y + z);
    const double xx = x * x, xy = x * y, xz = x * z, yy = y * y, yz = y * z, zz = z * z;
    a1[0] += x, a1[1] += y, a1[2] += z;
    a2[0] += xx, a2[1] += xy, a2[2] += xz, a2[3] += yy, a2[4] += yz, a2[5] += zz;
    a3[0] += xx * x, a3[1] += xx * y, a3[2] += xx * z, a3[3] += xy * y, a3[4] += xy * z;
    a3[5] += xz * z, a3[6] += yy * y, a3[7] += yy * z, a3[8] += yz * z, a3[9] += zz * z;
  }
  std::copy(a1, a1 + 3, m.m1);
  std::copy(a2, a2 + 6, m.m2);
  std::copy(a3, a3 + 10, m.m3);
  m.bad = bad;
  return m;
}

// Index of the symmetric third-moment component (i <= j <= k).
int idx3(int i, int j, int k) {
  std::array<int, 3> a{i, j, k};
  std::sort(a.begin(), a.end());
  static const int table[3][3][3] = {
      {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}}, {{1, 3, 4}, {3, 6, 7}, {4, 7, 8}}, {{2, 4, 5}, {4, 7, 8}, {5, 8, 9}}};
  return table[a[0]][a[1]][a[2]];
}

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
          throw InvalidInput(str("point ", i, " is not finite (", p[3 * i], ", ", p[3 * i + 1], ", ", p[3 * i + 2], ")"));
  }

  Moments m;
  if (n >= 200000) {
    Moments second;
    std::thread worker([&] { second = accumulate(p, n / 2, n, s); });
    m = accumulate(p, 0, n / 2, s);
    worker.join();
    m.add(second);
  } else {
    m = accumulate(p, 0, n, s);
  }
  if (m.bad) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(p[3 * i] + p[3 * i + 1] + p[3 * i + 2]))
        throw InvalidInput(str("point ", i, " is not finite (", p[3 * i], ", ", p[3 * i + 1], ", ", p[3 * i + 2], ")"));
  }

  const double inv = 1.0 / static_cast<double>(n);
  const Eigen::Vector3d mu(m.m1[0] * inv, m.m1[1] * inv, m.m1[2] * inv);  // mean - s
  Eigen::Matrix3d S;  // raw second moments about s, / n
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

  // Central third moments T_ijk = E[d_i d_j d_k] with d = (p - s) - mu.
  auto raw3 = [&](int i, int j, int k) { return m.m3[idx3(i, j, k)] * inv; };
  auto raw2 = [&](int i, int j) { return S(i, j); };
  double T[3][3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        T[i][j][k] = raw3(i, j, k) - mu[i] * raw2(j, k) - mu[j] * raw2(i, k) - mu[k] * raw2(i, j) +
                     2 * mu[i] * mu[j] * mu[k];
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d e = f.axes.col(a);
    double t = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) t += T[i][j][k] * e[i] * e[j] * e[k];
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
    if (sign < 0) f.axes.col(a) = -e;
  }
  f.axes.col(2) = f.axes.col(0).cross(f.axes.col(1));
  return f;
}

}  // namespace rvc::vision

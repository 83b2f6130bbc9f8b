// Cartesian trajectories: a path sampled through a timing law, with orientation.
#include <algorithm>
#include <cmath>
#include <vector>

#include "../parallel.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/path.hpp"

namespace rvc::traj {
namespace {

// Times per thread below which one thread samples faster (a thread starts in about 30 us).
constexpr std::size_t kParallelTimes = 16384;

void require_rotation(const Eigen::Matrix3d& R, const char* name) {
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (!R.allFinite() || err > 1e-9 || R.determinant() < 0.0)
    throw InvalidInput(str(name, " is not a rotation matrix (|R^T R - I| = ", err, ", det = ", R.determinant(), ")"));
}

}  // namespace

CartesianTrajectory::CartesianTrajectory(Path path, PiecewisePolynomial timing, Orientation orientation,
                                         const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1)
    : path_(std::move(path)), timing_(std::move(timing)), orientation_(orientation), R0_(R0) {
  if (timing_.dof() != 1) throw InvalidInput(str("timing must have 1 dof (s(t)), got ", timing_.dof()));
  const double L = path_.length(), tol = 1e-9 * std::max(1.0, L);
  const double s0 = timing_(timing_.t0())[0], s1 = timing_(timing_.t1())[0];
  if (std::abs(s0) > tol || std::abs(s1 - L) > tol)
    throw InvalidInput(str("timing runs from s=", s0, " to s=", s1, "; the path needs 0 to its length ", L));
  require_rotation(R0, "R0");
  require_rotation(R1, "R1");
  q0_ = Eigen::Quaterniond(R0);
  q1_ = Eigen::Quaterniond(R1);
  if (orientation_ == Orientation::Spline) throw InvalidInput("Orientation::Spline takes an OrientationSpline");
  if (orientation_ == Orientation::Slerp && L > 0) {
    Eigen::Quaterniond d = q0_.conjugate() * q1_;
    if (d.w() < 0) d.coeffs() *= -1.0;  // the shorter way, as slerp takes
    const double sv = d.vec().norm();
    if (sv > 0) slerp_axis_ = R0 * (2.0 * std::atan2(sv, d.w()) / sv * d.vec()) / L;
  }
}

CartesianTrajectory::CartesianTrajectory(Path path, PiecewisePolynomial timing, OrientationSpline orientation)
    : CartesianTrajectory(std::move(path), std::move(timing), Orientation::Constant) {
  const double L = path_.length(), tol = 1e-9 * std::max(1.0, L);
  if (std::abs(orientation.t0()) > tol || std::abs(orientation.t1() - L) > tol)
    throw InvalidInput(str("the orientation spline runs over s in [", orientation.t0(), ", ", orientation.t1(),
                           "]; the path needs [0, ", L, "] (its times are arc lengths)"));
  orientation_ = Orientation::Spline;
  spline_ = std::make_shared<const OrientationSpline>(std::move(orientation));
}

void CartesianTrajectory::sample(const double* t, std::size_t n, double* s_out, double* p, double* v, double* a,
                                 double* j, double* R, double* frame, double* w, double* dw) const {
  // Blocks of kBlock times keep the timing's and the path's intermediate values in cache;
  // large calls spread the blocks over threads.
  constexpr std::size_t kBlock = 512;
  auto run = [&](int, std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; b += kBlock) {
      const std::size_t m = std::min(kBlock, end - b);
      auto at = [b](double* x, int width) { return x ? x + width * b : nullptr; };
      try {
        sample_block(t + b, m, at(s_out, 1), at(p, 3), at(v, 3), at(a, 3), at(j, 3), at(R, 9), at(frame, 9), at(w, 3),
                     at(dw, 3));
      } catch (const InvalidInput&) {  // name the time by its index in the whole call
        for (std::size_t i = b; i < b + m; ++i)
          if (!std::isfinite(t[i])) throw InvalidInput(str("t[", i, "]=", t[i], " is not finite"));
        throw;
      }
    }
  };
  detail::for_parts(n >= 2 * kParallelTimes ? detail::parts_for(n, kParallelTimes) : 1, n, kBlock, run);
}

void CartesianTrajectory::sample_block(const double* t, std::size_t n, double* s_out, double* p, double* v, double* a,
                                       double* j, double* R, double* frame, double* w, double* dw) const {
  thread_local std::vector<double> sd, d, fr;
  sd.resize(4 * n);
  d.resize(12 * n);
  double* sdk[5] = {sd.data(), sd.data() + n, sd.data() + 2 * n, sd.data() + 3 * n, nullptr};
  timing_.evaluate(t, n, 3, sdk);
  const bool need_frame = frame || (R && (orientation_ == Orientation::Frenet || orientation_ == Orientation::Normal));
  if (need_frame) fr.resize(9 * n);
  double* dk[4] = {d.data(), d.data() + 3 * n, d.data() + 6 * n, d.data() + 9 * n};
  path_.evaluate(sdk[0], n, dk, need_frame ? fr.data() : nullptr);
  const double L = path_.length();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = sdk[0][i], s1 = sdk[1][i], s2 = sdk[2][i], s3 = sdk[3][i];
    if (s_out) s_out[i] = s;
    for (int c = 0; c < 3; ++c) {
      const double d1 = dk[1][3 * i + c], d2 = dk[2][3 * i + c], d3 = dk[3][3 * i + c];
      if (p) p[3 * i + c] = dk[0][3 * i + c];
      if (v) v[3 * i + c] = d1 * s1;
      if (a) a[3 * i + c] = d2 * s1 * s1 + d1 * s2;
      if (j) j[3 * i + c] = d3 * s1 * s1 * s1 + 3.0 * d2 * s1 * s2 + d1 * s3;
    }
    if (frame) std::copy_n(fr.data() + 9 * i, 9, frame + 9 * i);
    if (w || dw) {
      Eigen::Vector3d wi = Eigen::Vector3d::Zero(), dwi = Eigen::Vector3d::Zero();
      if (orientation_ == Orientation::Frenet || orientation_ == Orientation::Normal) {
        const Eigen::Vector3d d1(dk[1] + 3 * i), d2(dk[2] + 3 * i), d3(dk[3] + 3 * i);
        const Eigen::Vector3d k = d1.cross(d2);  // curvature times binormal: the frame's turn per unit s
        wi = s1 * k;
        dwi = s2 * k + s1 * s1 * d1.cross(d3);
      } else if (orientation_ == Orientation::Slerp) {
        wi = s1 * slerp_axis_;
        dwi = s2 * slerp_axis_;
      } else if (orientation_ == Orientation::Spline) {
        Eigen::Matrix3d Rs;
        Eigen::Vector3d ws, dws;
        spline_->eval(s, Rs, ws, dws);
        wi = s1 * ws;
        dwi = s1 * s1 * dws + s2 * ws;
      }
      for (int c = 0; c < 3; ++c) {
        if (w) w[3 * i + c] = wi[c];
        if (dw) dw[3 * i + c] = dwi[c];
      }
    }
    if (!R) continue;
    double* Ri = R + 9 * i;  // row-major
    switch (orientation_) {
      case Orientation::Constant:
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Ri[3 * r + c] = R0_(r, c);
        break;
      case Orientation::Frenet:
        std::copy_n(fr.data() + 9 * i, 9, Ri);
        break;
      case Orientation::Normal: {  // x = t, z = n, y = z x x
        const double* F = fr.data() + 9 * i;
        const Eigen::Vector3d tt(F[0], F[3], F[6]), nn(F[1], F[4], F[7]), y = nn.cross(tt);
        for (int r = 0; r < 3; ++r) Ri[3 * r] = tt[r], Ri[3 * r + 1] = y[r], Ri[3 * r + 2] = nn[r];
        break;
      }
      case Orientation::Slerp: {
        const Eigen::Matrix3d M = q0_.slerp(std::clamp(s / L, 0.0, 1.0), q1_).toRotationMatrix();
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Ri[3 * r + c] = M(r, c);
        break;
      }
      case Orientation::Spline: {
        Eigen::Matrix3d M;
        Eigen::Vector3d ws, dws;
        spline_->eval(s, M, ws, dws);
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Ri[3 * r + c] = M(r, c);
        break;
      }
    }
  }
}

}  // namespace rvc::traj

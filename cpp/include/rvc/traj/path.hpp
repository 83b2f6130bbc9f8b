// Geometric paths in 3-D parametrised by arc length: lines, circular arcs and composites
// (B&M section 4.5 / 8.2; report sections 1.5, 1.6), and Cartesian trajectories along them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "rvc/traj/orientation_spline.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

/// One primitive. Line: p(s) = a + s e1. Arc of radius r about the axis n through the
/// centre a, starting at a + r e1 and turning towards e2 = n x e1:
/// p(s) = a + r (cos(s/r) e1 + sin(s/r) e2).
struct Segment {
  enum class Kind { Line, Arc };
  Kind kind = Kind::Line;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(),
                  n = Eigen::Vector3d::UnitZ();
  double radius = 0.0, length = 0.0;

  /// p and its first three derivatives with respect to arc length at local s.
  void eval(double s, Eigen::Vector3d d[4]) const;
  Eigen::Vector3d start() const;
  Eigen::Vector3d end() const;
};

/// The straight line from p0 to p1 (distinct points).
Segment line(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1);
/// The arc about `center` from `start`, turning by `angle` (radians, sign by the right-hand
/// rule about `normal`); `normal` must be perpendicular to start - center.
Segment arc(const Eigen::Vector3d& center, const Eigen::Vector3d& start, const Eigen::Vector3d& normal, double angle);
/// The arc from p0 through p_mid to p1 (not collinear).
Segment arc_through(const Eigen::Vector3d& p0, const Eigen::Vector3d& p_mid, const Eigen::Vector3d& p1);

/// A path: consecutive segments meeting end to start, parametrised by arc length on [0, L].
///
/// Frenet frame: t = p', n = p''/|p''|, b = t x n. On a straight segment n is undefined;
/// rvc takes the normal of the nearest arc before it (else after it) made perpendicular to
/// t, and on a path without arcs the unit vector perpendicular to t closest to +z (+x when t
/// is almost vertical).
class Path {
 public:
  /// Throws rvc::InvalidInput naming the segment when consecutive segments are more than
  /// `tolerance` apart.
  explicit Path(std::vector<Segment> segments, double tolerance = 1e-9);

  double length() const { return starts_.back(); }
  const std::vector<Segment>& segments() const { return segs_; }
  /// Arc length at which each segment starts, and L at the end (size segments + 1).
  const std::vector<double>& starts() const { return starts_; }

  /// p, p', p'', p''' at arc lengths s (clamped to [0, L]); each output (n, 3) row-major or
  /// null. frame (n, 3, 3) row-major receives the Frenet frame [t n b] as columns, or null.
  void evaluate(const double* s, std::size_t n, double* const d[4], double* frame) const;

  /// Replaces every corner between two lines by a tangent arc of `radius` (corners that
  /// are too tight for it raise rvc::InvalidInput).
  Path blended(double radius) const;

 private:
  int find(double s, int hint) const;
  std::vector<Segment> segs_;
  std::vector<double> starts_;
  std::vector<Eigen::Vector3d> line_normals_;  // the convention above, per segment
};

/// Great-circle arcs through points on the sphere, in order (report section 1.6).
/// Points farther than `tolerance` (relative to the radius) from the sphere, coincident or
/// antipodal consecutive points raise rvc::InvalidInput with the reason.
Path sphere_path(const Eigen::Vector3d& center, double radius, const std::vector<Eigen::Vector3d>& points,
                 double tolerance = 1e-9);

/// How a Cartesian trajectory orients the end effector.
enum class Orientation { Constant, Frenet, Normal, Slerp, Spline };

/// A path with a timing law s(t) (a 1-dof trajectory from 0 to the path length).
/// Orientation: Constant (R0), Frenet (R = [t n b]), Normal (x along t, z along n: on a
/// sphere path z points to the centre), Slerp (from R0 to R1, the fraction s/L), Spline (an
/// OrientationSpline whose times are arc lengths from 0 to L: its waypoint rotations are
/// reached where the path is at those arc lengths).
class CartesianTrajectory {
 public:
  CartesianTrajectory(Path path, PiecewisePolynomial timing, Orientation orientation,
                      const Eigen::Matrix3d& R0 = Eigen::Matrix3d::Identity(),
                      const Eigen::Matrix3d& R1 = Eigen::Matrix3d::Identity());
  /// Orientation::Spline; throws rvc::InvalidInput unless the spline runs over [0, L].
  CartesianTrajectory(Path path, PiecewisePolynomial timing, OrientationSpline orientation);

  const Path& path() const { return path_; }
  const PiecewisePolynomial& timing() const { return timing_; }
  Orientation orientation() const { return orientation_; }

  /// At n times: s (n), p, v, a, j (n, 3), R and the Frenet frame (n, 3, 3), the angular
  /// velocity w and acceleration dw (n, 3, base frame: dR/dt = [w]x R), all row-major; any
  /// output may be null. The Frenet and normal frames turn at w = s' p' x p'' (zero on lines,
  /// s'/r about an arc's axis), so w steps where a line meets an arc. v = p' s', a = p'' s'^2 + p' s'', j = p''' s'^3 +
  /// 3 p'' s' s'' + p' s'''. Large calls run on several threads (RVC_NUM_THREADS caps them); throws rvc::InvalidInput
  /// naming the first non-finite time.
  void sample(const double* t, std::size_t n, double* s, double* p, double* v, double* a, double* j, double* R,
              double* frame, double* w = nullptr, double* dw = nullptr) const;

  /// The orientation spline (Orientation::Spline), else null.
  const OrientationSpline* orientation_spline() const { return spline_.get(); }

 private:
  void sample_block(const double* t, std::size_t n, double* s, double* p, double* v, double* a, double* j, double* R,
                    double* frame, double* w, double* dw) const;

  Path path_;
  PiecewisePolynomial timing_;
  Orientation orientation_;
  Eigen::Quaterniond q0_, q1_;
  Eigen::Matrix3d R0_;
  Eigen::Vector3d slerp_axis_ = Eigen::Vector3d::Zero();  // R0 Log(R0^T R1) / L: w = it times ds/dt
  std::shared_ptr<const OrientationSpline> spline_;
};

}  // namespace rvc::traj

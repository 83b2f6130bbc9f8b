// Line and arc primitives, composite paths, corner blending and sphere geodesics.
#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"
#include "rvc/traj/path.hpp"

namespace rvc::traj {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_finite(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite()) throw InvalidInput(str(name, "=(", v[0], ", ", v[1], ", ", v[2], ") is not finite"));
}

// Unit vector perpendicular to u closest to `ref` (u unit).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& u, const Eigen::Vector3d& ref) {
  return (ref - ref.dot(u) * u).normalized();
}

}  // namespace

void Segment::eval(double s, Eigen::Vector3d d[4]) const {
  if (kind == Kind::Line) {
    d[0] = a + s * e1;
    d[1] = e1;
    d[2].setZero();
    d[3].setZero();
    return;
  }
  const double phi = s / radius, c = std::cos(phi), sn = std::sin(phi);
  const Eigen::Vector3d radial = c * e1 + sn * e2, tangent = c * e2 - sn * e1;
  d[0] = a + radius * radial;
  d[1] = tangent;
  d[2] = -radial / radius;
  d[3] = -tangent / (radius * radius);
}

Eigen::Vector3d Segment::start() const { return kind == Kind::Line ? a : Eigen::Vector3d(a + radius * e1); }

Eigen::Vector3d Segment::end() const {
  Eigen::Vector3d d[4];
  eval(length, d);
  return d[0];
}

Segment line(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  require_finite(p0, "p0");
  require_finite(p1, "p1");
  const double L = (p1 - p0).norm();
  if (!(L > 0.0)) throw InvalidInput("line: p0 and p1 coincide");
  Segment s;
  s.kind = Segment::Kind::Line;
  s.a = p0;
  s.e1 = (p1 - p0) / L;
  s.length = L;
  return s;
}

Segment arc(const Eigen::Vector3d& center, const Eigen::Vector3d& start, const Eigen::Vector3d& normal, double angle) {
  require_finite(center, "center");
  require_finite(start, "start");
  require_finite(normal, "normal");
  if (!std::isfinite(angle) || angle == 0.0)
    throw InvalidInput(str("arc: angle=", angle, " must be finite and nonzero"));
  const Eigen::Vector3d r = start - center;
  const double radius = r.norm(), nn = normal.norm();
  if (!(radius > 0.0)) throw InvalidInput("arc: start coincides with center");
  if (!(nn > 0.0)) throw InvalidInput("arc: normal is zero");
  Segment s;
  s.kind = Segment::Kind::Arc;
  s.a = center;
  s.e1 = r / radius;
  s.n = normal / nn;
  const double c = s.n.dot(s.e1);
  if (std::abs(c) > 1e-9)
    throw InvalidInput(str("arc: normal is not perpendicular to start - center (cosine ", c, ")"));
  s.n = (s.n - c * s.e1).normalized();
  if (angle < 0.0) s.n = -s.n, angle = -angle;
  s.e2 = s.n.cross(s.e1);
  s.radius = radius;
  s.length = radius * angle;
  return s;
}

Segment arc_through(const Eigen::Vector3d& p0, const Eigen::Vector3d& p_mid, const Eigen::Vector3d& p1) {
  require_finite(p0, "p0");
  require_finite(p_mid, "p_mid");
  require_finite(p1, "p1");
  const Eigen::Vector3d u = p_mid - p0, v = p1 - p0, w = u.cross(v);
  const double w2 = w.squaredNorm(), scale = std::max(u.squaredNorm(), v.squaredNorm());
  if (!(w2 > 1e-24 * scale * scale) || scale == 0.0)
    throw InvalidInput("arc_through: the three points are collinear (or coincide)");
  // Circumcentre of the triangle (p0, p_mid, p1).
  const Eigen::Vector3d center = p0 + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
  const Eigen::Vector3d n = w / std::sqrt(w2);  // p0 -> p_mid -> p1 turns counter-clockwise about n
  const Eigen::Vector3d e1 = (p0 - center).normalized(), e2 = n.cross(e1), r1 = p1 - center;
  double phi = std::atan2(r1.dot(e2), r1.dot(e1));
  if (phi <= 0.0) phi += 2.0 * kPi;
  return arc(center, p0, n, phi);
}

Path::Path(std::vector<Segment> segments, double tolerance) : segs_(std::move(segments)) {
  if (segs_.empty()) throw InvalidInput("a path needs at least one segment");
  starts_.reserve(segs_.size() + 1);
  starts_.push_back(0.0);
  for (std::size_t k = 0; k < segs_.size(); ++k) {
    if (!(segs_[k].length > 0.0) || !std::isfinite(segs_[k].length))
      throw InvalidInput(str("segment ", k, " has length ", segs_[k].length));
    if (k > 0) {
      const Eigen::Vector3d prev = segs_[k - 1].end();
      const double gap = (segs_[k].start() - prev).norm();
      if (gap > tolerance * std::max(1.0, prev.norm()))
        throw InvalidInput(str("segment ", k, " starts ", gap, " away from the end of segment ", k - 1, " (tolerance ",
                               tolerance, ")"));
    }
    starts_.push_back(starts_.back() + segs_[k].length);
  }
  // Normals on straight segments: from the nearest arc before, else after, else +z / +x.
  line_normals_.resize(segs_.size());
  for (std::size_t k = 0; k < segs_.size(); ++k) {
    if (segs_[k].kind == Segment::Kind::Arc) continue;
    const Eigen::Vector3d u = segs_[k].e1;
    Eigen::Vector3d ref = std::abs(u.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    bool found = false;
    for (std::size_t d = 1; d <= segs_.size() && !found; ++d)
      for (std::ptrdiff_t j :
           {static_cast<std::ptrdiff_t>(k) - static_cast<std::ptrdiff_t>(d), static_cast<std::ptrdiff_t>(k + d)}) {
        if (j < 0 || j >= static_cast<std::ptrdiff_t>(segs_.size()) || segs_[j].kind != Segment::Kind::Arc) continue;
        Eigen::Vector3d dd[4];
        segs_[j].eval(j < static_cast<std::ptrdiff_t>(k) ? segs_[j].length : 0.0, dd);
        const Eigen::Vector3d an = dd[2].normalized();
        if ((an - an.dot(u) * u).norm() > 1e-6) {
          ref = an;
          found = true;
          break;
        }
      }
    line_normals_[k] = perpendicular(u, ref);
  }
}

int Path::find(double s, int hint) const {
  const int m = static_cast<int>(segs_.size());
  if (starts_[hint] <= s && (s < starts_[hint + 1] || hint == m - 1)) return hint;
  if (hint + 1 < m && starts_[hint + 1] <= s && (s < starts_[hint + 2] || hint + 1 == m - 1)) return hint + 1;
  return std::clamp(static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), s) - starts_.begin()) - 1, 0,
                    m - 1);
}

void Path::evaluate(const double* s, std::size_t n, double* const d[4], double* frame) const {
  int k = 0;
  Eigen::Vector3d dd[4];
  const double L = length();
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(s[i])) throw InvalidInput(str("s[", i, "] is nan"));
    const double si = std::clamp(s[i], 0.0, L);
    k = find(si, k);
    const Segment& seg = segs_[k];
    seg.eval(std::clamp(si - starts_[k], 0.0, seg.length), dd);
    for (int r = 0; r < 4; ++r)
      if (d[r]) Eigen::Map<Eigen::Vector3d>(d[r] + 3 * i) = dd[r];
    if (frame) {
      const Eigen::Vector3d t = dd[1];
      const Eigen::Vector3d nn =
          seg.kind == Segment::Kind::Arc ? Eigen::Vector3d(dd[2] * seg.radius) : line_normals_[k];
      const Eigen::Vector3d b = t.cross(nn);
      double* F = frame + 9 * i;  // row-major 3x3 with columns t, n, b
      for (int r = 0; r < 3; ++r) F[3 * r] = t[r], F[3 * r + 1] = nn[r], F[3 * r + 2] = b[r];
    }
  }
}

Path Path::blended(double radius) const {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InvalidInput(str("blend radius=", radius, " must be positive"));
  const std::size_t m = segs_.size();
  std::vector<double> trim(m + 1, 0.0);  // trim[k]: cut at the junction before segment k
  std::vector<bool> blend(m + 1, false);
  for (std::size_t k = 1; k < m; ++k) {
    const Segment &a = segs_[k - 1], &b = segs_[k];
    if (a.kind != Segment::Kind::Line || b.kind != Segment::Kind::Line) continue;
    const double c = std::clamp(a.e1.dot(b.e1), -1.0, 1.0), theta = std::acos(c);
    if (theta < 1e-9) continue;  // straight on: nothing to round
    if (kPi - theta < 1e-9) throw InvalidInput(str("corner ", k, ": the path reverses; no arc can blend it"));
    trim[k] = radius * std::tan(0.5 * theta);
    blend[k] = true;
  }
  std::vector<Segment> out;
  for (std::size_t k = 0; k < m; ++k) {
    const Segment& s = segs_[k];
    if (blend[k]) {  // the arc from the previous line into this one
      const Segment& a = segs_[k - 1];
      const Eigen::Vector3d corner = s.a, tangent_point = corner - trim[k] * a.e1;
      const Eigen::Vector3d inward = perpendicular(a.e1, s.e1);
      const Eigen::Vector3d axis = a.e1.cross(s.e1).normalized();
      out.push_back(
          arc(tangent_point + radius * inward, tangent_point, axis, std::acos(std::clamp(a.e1.dot(s.e1), -1.0, 1.0))));
    }
    if (s.kind == Segment::Kind::Line) {
      const double rest = s.length - trim[k] - trim[k + 1];
      if (rest < -1e-12 * s.length)
        throw InvalidInput(str("segment ", k, ": blending with radius ", radius, " needs ", trim[k] + trim[k + 1],
                               " of its length ", s.length));
      if (rest > 1e-12 * s.length) {
        Segment t = s;
        t.a = s.a + trim[k] * s.e1;
        t.length = rest;
        out.push_back(t);
      }
    } else {
      out.push_back(s);
    }
  }
  return Path(std::move(out));
}

Path sphere_path(const Eigen::Vector3d& center, double radius, const std::vector<Eigen::Vector3d>& points,
                 double tolerance) {
  require_finite(center, "center");
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InvalidInput(str("radius=", radius, " must be positive"));
  if (points.size() < 2) throw InvalidInput(str("sphere_path needs at least 2 points, got ", points.size()));
  std::vector<Eigen::Vector3d> u(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(points[i], "point");
    const Eigen::Vector3d r = points[i] - center;
    const double off = std::abs(r.norm() - radius);
    if (off > tolerance * radius)
      throw InvalidInput(str("points[", i, "] is ", off, " off the sphere of radius ", radius, " (tolerance ",
                             tolerance * radius, ")"));
    u[i] = r.normalized();
  }
  std::vector<Segment> arcs;
  for (std::size_t i = 0; i + 1 < u.size(); ++i) {
    const Eigen::Vector3d axis = u[i].cross(u[i + 1]);
    const double s = axis.norm(), c = u[i].dot(u[i + 1]);
    if (s < 1e-9) {
      if (c > 0.0) throw InvalidInput(str("points[", i, "] and points[", i + 1, "] coincide"));
      throw InvalidInput(
          str("points[", i, "] and points[", i + 1, "] are antipodal: every great circle through them is a geodesic"));
    }
    arcs.push_back(arc(center, center + radius * u[i], axis / s, std::atan2(s, c)));  // r_g = r1 x r2
  }
  return Path(std::move(arcs));
}

}  // namespace rvc::traj

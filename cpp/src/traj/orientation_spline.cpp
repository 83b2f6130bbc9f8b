// Orientation splines: slerp chains, SQUAD with C1 control points for unequal intervals,
// and the C2 cubic in the tangent space (Newton on the knot angular velocities).
#include "rvc/traj/orientation_spline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../parallel.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/linear_solvers.hpp"
#include "so3.hpp"

namespace rvc::traj {

using detail::exp_quat;
using detail::exp_so3;
using detail::jr;
using detail::jr_dot;
using detail::jr_inverse;
using detail::JrCoefficients;
using detail::log_quat;
using detail::log_so3;
using detail::skew;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAntipodal = 1e-9;  // steps within this of pi have no unique geodesic
constexpr int kNewtonIterations = 50;
constexpr std::size_t kParallelTimes = 16384;  // a sample takes ~0.2 us: a thread pays from here

Vector3d log_matrix(const Matrix3d& R) { return log_so3(Eigen::Quaterniond(R).normalized()); }

/// d/dv of jr_dot(theta, v, v): the Newton Jacobian of the velocity term of the angular
/// acceleration.
Matrix3d jr_dot_jacobian(const Vector3d& theta, const Vector3d& v, const JrCoefficients& k) {
  const double rate = theta.dot(v);
  const Matrix3d S = skew(theta);
  return -k.d1 * (S * v * theta.transpose() + rate * S) + k.d2 * (S * S * v * theta.transpose() + rate * S * S) +
         k.c2 * (2.0 * theta * v.transpose() - rate * Matrix3d::Identity() - v * theta.transpose());
}

}  // namespace

OrientationSpline::OrientationSpline(std::vector<double> times, std::vector<Eigen::Quaterniond> rotations,
                                     OrientationMethod method, std::optional<Vector3d> w0, std::optional<Vector3d> w1)
    : t_(std::move(times)), q_(std::move(rotations)), method_(method) {
  const std::size_t n = t_.size();
  if (n < 2) throw InvalidInput(str("an orientation spline needs at least 2 waypoints, got ", n));
  if (q_.size() != n) throw InvalidInput(str("got ", n, " times but ", q_.size(), " rotations"));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_[i])) throw InvalidInput(str("times[", i, "] = ", t_[i], " is not finite"));
    if (i > 0 && !(t_[i] > t_[i - 1]))
      throw InvalidInput(
          str("times must be strictly increasing: times[", i, "] = ", t_[i], " <= times[", i - 1, "] = ", t_[i - 1]));
  }
  for (const auto* w : {&w0, &w1})
    if (*w && !std::isfinite((*w)->norm()))
      throw InvalidInput(
          str(w == &w0 ? "w0" : "w1", " must be finite, got [", (**w)(0), ", ", (**w)(1), ", ", (**w)(2), "]"));
  R_.resize(n);
  step_.resize(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    q_[i].normalize();
    if (i > 0 && q_[i].dot(q_[i - 1]) < 0) q_[i].coeffs() *= -1.0;
    R_[i] = q_[i].toRotationMatrix();
    if (i == 0) continue;
    step_[i - 1] = log_so3(q_[i - 1].conjugate() * q_[i]);
    const double angle = step_[i - 1].norm();
    if (angle >= kPi - kAntipodal)
      throw InvalidInput(str("rotations[", i - 1, "] and rotations[", i, "] are ", angle,
                             " rad apart (pi): the geodesic between them is not unique"));
  }
  if (!std::isfinite(t_.back() - t_.front()))
    throw InvalidInput(str("times run from ", t_.front(), " to ", t_.back(), ": their span overflows"));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    // Slerp divides the step by h; squad and the cubic by up to h^2 and h^3 (those must not
    // underflow: a subnormal h^3 loses the digits that make the cubic C2).
    const double h = t_[i + 1] - t_[i], angle = step_[i].norm();
    const bool slerp = method_ == OrientationMethod::Slerp;
    const bool overflow = !std::isfinite(angle / h) || (!slerp && !std::isfinite(angle / (h * h)));
    if (overflow || (!slerp && !(h * h * h >= std::numeric_limits<double>::min())))
      throw InvalidInput(str("times[", i + 1, "] - times[", i, "] = ", h, " s is too short",
                             overflow ? str(" for the step of ", angle, " rad: its angular rates overflow")
                                      : std::string(" for method '") +
                                            (method_ == OrientationMethod::Cubic ? "cubic" : "squad") +
                                            "' (h^3 underflows)"));
  }
  if (method_ == OrientationMethod::Cubic)
    solve_cubic(w0, w1);
  else if (method_ == OrientationMethod::Squad)
    squad_points(w0, w1);
  else if (w0 || w1)
    throw InvalidInput("method 'slerp' has constant angular velocity on each interval: w0 and w1 do not apply");
}

void OrientationSpline::squad_points(std::optional<Vector3d> w0, std::optional<Vector3d> w1) {
  const std::size_t n = t_.size();
  alpha_.assign(n, Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ha = t_[i] - t_[i - 1], hb = t_[i + 1] - t_[i];
    alpha_[i] = (hb * step_[i - 1] - ha * step_[i]) / (2.0 * (ha + hb));
  }
  if (w0) alpha_[0] = 0.5 * ((t_[1] - t_[0]) * (R_[0].transpose() * *w0) - step_[0]);
  if (w1) alpha_[n - 1] = 0.5 * (step_[n - 2] - (t_[n - 1] - t_[n - 2]) * (R_[n - 1].transpose() * *w1));
  // Inner control points turn less than pi/2 from their waypoints (half the larger step), and
  // so must the end ones: then the two rotations each piece slerps between never pass 2 pi
  // apart as quaternions, where the construction has no defined axis and jumps.
  for (std::size_t i : {std::size_t{0}, n - 1})
    if (alpha_[i].norm() >= kPi / 2 - kAntipodal)
      throw InvalidInput(str("squad: the control rotation at waypoint ", i, " turns ", alpha_[i].norm(),
                             " rad from it (pi/2 or more): ", (i == 0 ? "w0" : "w1"),
                             " is too fast for the interval next to it"));
  s_.resize(n);
  for (std::size_t i = 0; i < n; ++i) s_[i] = q_[i] * exp_quat(alpha_[i]);
  inner_step_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) inner_step_[i] = log_quat(s_[i].conjugate() * s_[i + 1]);
}

// Unknowns: the body angular velocities om[k] at the knots. Piece i (length h, step D,
// J = Jr(D), Ji = J^-1) is the Hermite cubic with theta'(0) = om[i], theta'(h) = Ji om[i+1];
// at an inner knot k = i + 1 the body angular accelerations of the two pieces agree:
//   (2/h_i) J_i om[i] + (4/h_i + 4/h_k) om[k] + (2/h_k) Ji_k om[k+1] + f_i(Ji_i om[k])
//     = 6 D_i / h_i^2 + 6 D_k / h_k^2,     f(v) = d/dt[Jr(D)] v at theta' = v.
void OrientationSpline::solve_cubic(std::optional<Vector3d> w0, std::optional<Vector3d> w1) {
  const std::size_t n = t_.size(), m = 3 * n;
  std::vector<double> h(n - 1);
  std::vector<Matrix3d> J(n - 1), Ji(n - 1);
  std::vector<JrCoefficients> K;
  K.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    K.emplace_back(step_[i].norm());
    J[i] = jr(step_[i], K[i]);
    Ji[i] = jr_inverse(step_[i]);
  }
  const Matrix3d I = Matrix3d::Identity();
  std::vector<Vector3d> om(n, Vector3d::Zero());
  double scale = 0.0;  // the size of the angular velocities, for the convergence test
  for (std::size_t i = 0; i + 1 < n; ++i) scale = std::max(scale, step_[i].norm() / h[i]);
  if (w0) scale = std::max(scale, w0->norm());
  if (w1) scale = std::max(scale, w1->norm());

  // Residuals F and (when A is given) the Newton matrix at om; `linear` drops the velocity
  // terms f (the first, linear, solve).
  auto assemble = [&](bool linear, const std::vector<Vector3d>& om, BandMatrix* A, std::vector<double>& F) {
    auto put = [&](std::size_t row, std::size_t col, const Matrix3d& B) {
      if (!A) return;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) (*A)(3 * row + r, 3 * col + c) += B(r, c);
    };
    auto set_f = [&](std::size_t row, const Vector3d& v) {
      for (int r = 0; r < 3; ++r) F[3 * row + r] = v(r);
    };
    // Knot 0.
    if (w0) {
      const double s = 4.0 / h[0];
      put(0, 0, s * I);
      set_f(0, s * (om[0] - R_[0].transpose() * *w0));
    } else {
      put(0, 0, (4.0 / h[0]) * I);
      put(0, 1, (2.0 / h[0]) * Ji[0]);
      set_f(0, (4.0 / h[0]) * om[0] + (2.0 / h[0]) * Ji[0] * om[1] - 6.0 * step_[0] / (h[0] * h[0]));
    }
    // Inner knots.
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const std::size_t i = k - 1;
      const Vector3d v = Ji[i] * om[k];
      Vector3d r = (2.0 / h[i]) * J[i] * om[i] + (4.0 / h[i] + 4.0 / h[k]) * om[k] + (2.0 / h[k]) * Ji[k] * om[k + 1] -
                   6.0 * step_[i] / (h[i] * h[i]) - 6.0 * step_[k] / (h[k] * h[k]);
      Matrix3d diag = (4.0 / h[i] + 4.0 / h[k]) * I;
      if (!linear) {
        r += jr_dot(step_[i], v, v, K[i]);
        diag += jr_dot_jacobian(step_[i], v, K[i]) * Ji[i];
      }
      put(k, i, (2.0 / h[i]) * J[i]);
      put(k, k, diag);
      put(k, k + 1, (2.0 / h[k]) * Ji[k]);
      set_f(k, r);
    }
    // Knot n - 1.
    const std::size_t e = n - 1, i = n - 2;
    if (w1) {
      const double s = 4.0 / h[i];
      put(e, e, s * I);
      set_f(e, s * (om[e] - R_[e].transpose() * *w1));
    } else {
      const Vector3d v = Ji[i] * om[e];
      Vector3d r = (2.0 / h[i]) * J[i] * om[i] + (4.0 / h[i]) * om[e] - 6.0 * step_[i] / (h[i] * h[i]);
      Matrix3d diag = (4.0 / h[i]) * I;
      if (!linear) {
        r += jr_dot(step_[i], v, v, K[i]);
        diag += jr_dot_jacobian(step_[i], v, K[i]) * Ji[i];
      }
      put(e, i, (2.0 / h[i]) * J[i]);
      put(e, e, diag);
      set_f(e, r);
    }
  };

  // Newton's method from the linear solution, each step halved until the residual falls
  // (the system is a smooth perturbation of a linear one, so full steps are the rule).
  std::vector<double> F(m), G(m);
  auto norm = [](const std::vector<double>& x) {  // the largest magnitude: no overflow on the way
    double s = 0.0;
    for (double v : x)
      if (!(std::abs(v) <= s)) s = std::abs(v);  // NaN propagates
    return s;
  };
  bool converged = false, stalled = false;
  double last = 0.0, residual = 0.0;
  std::vector<Vector3d> trial(n);
  for (int it = 0; it <= kNewtonIterations && !converged && !stalled; ++it) {
    BandMatrix A(m, 5, 5);
    assemble(it == 0, om, &A, F);
    const double before = it == 0 ? 0.0 : norm(F);
    try {
      A.solve(F.data());
    } catch (const InvalidInput&) {  // a singular Newton matrix: reported as no solution below
      stalled = true;
      residual = before;
      break;
    }
    double full = 0.0;  // the undamped step, which decides convergence
    for (std::size_t k = 0; k < n; ++k) {
      const double d = Vector3d(F[3 * k], F[3 * k + 1], F[3 * k + 2]).norm();
      if (!(d <= full)) full = d;  // NaN propagates
    }
    // Quadratic convergence: after a full step this small the next one is at rounding, where
    // the residual no longer falls, so the step is taken without the descent test.
    converged = it > 0 && full <= 1e-12 * std::max(scale, 1e-300);
    double lambda = 1.0;
    for (int halving = 0;; ++halving) {
      for (std::size_t k = 0; k < n; ++k) trial[k] = om[k] - lambda * Vector3d(F[3 * k], F[3 * k + 1], F[3 * k + 2]);
      if (it == 0 || converged) break;
      if (halving == 20) {  // no descent: a minimum of |F| that is not a root
        stalled = true;
        break;
      }
      assemble(false, trial, nullptr, G);
      if (norm(G) < before || before == 0.0) break;
      lambda *= 0.5;
    }
    residual = before;
    last = full;
    om.swap(trial);
  }
  if (!converged) {
    std::size_t worst = 0;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (step_[i].norm() / h[i] > step_[worst].norm() / h[worst]) worst = i;
    const std::string how = !std::isfinite(residual)
                                ? std::string("overflowed")
                                : str(stalled ? "stalled" : "did not converge",
                                      " with the angular-acceleration mismatch at ", residual, " rad/s^2");
    throw InvalidInput(str("no C2 cubic orientation spline found through these rotations: Newton's method ", how,
                           "; the steps are large for their intervals (", step_[worst].norm(), " rad in ", h[worst],
                           " s between waypoints ", worst, " and ", worst + 1,
                           "): add waypoints, lengthen the intervals or use method='squad'"));
  }
  coef_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vector3d a = om[i], v = Ji[i] * om[i + 1], D = step_[i];
    coef_[i].col(0) = a;
    coef_[i].col(1) = (3.0 * D - h[i] * (2.0 * a + v)) / (h[i] * h[i]);
    coef_[i].col(2) = (h[i] * (a + v) - 2.0 * D) / (h[i] * h[i] * h[i]);
    if (!coef_[i].allFinite())
      throw InvalidInput(str("the cubic orientation spline overflows on the interval [", t_[i], ", ", t_[i + 1],
                             "]: its rates are beyond the double range (end velocities or intervals too extreme)"));
  }
}

std::size_t OrientationSpline::find(double t) const {
  const auto it = std::upper_bound(t_.begin() + 1, t_.end() - 1, t);
  return static_cast<std::size_t>(it - t_.begin()) - 1;
}

void OrientationSpline::eval(double t, Matrix3d& R, Vector3d& w, Vector3d& dw) const {
  if (t < t_.front() || t > t_.back()) {
    R = t < t_.front() ? R_.front() : R_.back();
    w.setZero();
    dw.setZero();
    return;
  }
  const std::size_t i = find(t);
  const double h = t_[i + 1] - t_[i], tau = t - t_[i];
  Vector3d om, dom;  // body angular velocity and acceleration
  if (method_ == OrientationMethod::Slerp) {
    R = R_[i] * exp_so3(tau / h * step_[i]);
    om = step_[i] / h;
    dom.setZero();
  } else if (method_ == OrientationMethod::Cubic) {
    const Matrix3d& c = coef_[i];
    const Vector3d th = tau * (c.col(0) + tau * (c.col(1) + tau * c.col(2)));
    const Vector3d thd = c.col(0) + tau * (2.0 * c.col(1) + 3.0 * tau * c.col(2));
    const Vector3d thdd = 2.0 * c.col(1) + 6.0 * tau * c.col(2);
    const JrCoefficients k(th.norm());
    R = R_[i] * exp_so3(th);
    om = jr(th, k) * thd;
    dom = jr(th, k) * thdd + jr_dot(th, thd, thd, k);
  } else {
    // R = A Exp(phi), A = q_i exp(u L), B = s_i exp(u M), phi = g(u) log(A^-1 B), g = 2u(1 - u),
    // all in quaternions without a change of sign (Shoemake's slerps); derivatives in u, then
    // divided by h (velocity) and h^2 (acceleration).
    const double u = tau / h, g = 2.0 * u * (1.0 - u), gd = 2.0 - 4.0 * u, gdd = -4.0;
    const Vector3d& L = step_[i];
    const Vector3d& M = inner_step_[i];
    const Eigen::Quaterniond qA = q_[i] * exp_quat(u * L);
    const Eigen::Quaterniond qD = qA.conjugate() * s_[i] * exp_quat(u * M);
    const Matrix3d A = qA.toRotationMatrix(), D = qD.toRotationMatrix();
    const Vector3d c = log_quat(qD);  // below 2 pi, where Jr^-1 holds
    const JrCoefficients kc(c.norm());
    const Vector3d DtL = D.transpose() * L;
    const Vector3d omD = M - DtL;  // body angular velocity of D
    const Matrix3d Jci = jr_inverse(c);
    const Vector3d cd = Jci * omD;
    const Vector3d cdd = Jci * (omD.cross(DtL) - jr_dot(c, cd, cd, kc));
    const Vector3d phi = g * c, phid = gd * c + g * cd, phidd = gdd * c + 2.0 * gd * cd + g * cdd;
    const JrCoefficients kp(phi.norm());
    const Matrix3d Q = exp_so3(phi), Jp = jr(phi, kp);
    const Vector3d QtL = Q.transpose() * L, Jphid = Jp * phid;
    R = A * Q;
    om = (QtL + Jphid) / h;
    dom = (-Jphid.cross(QtL) + Jp * phidd + jr_dot(phi, phid, phid, kp)) / (h * h);
  }
  w = R * om;
  dw = R * dom;
}

void OrientationSpline::sample(const double* t, std::size_t n, double* R, double* w, double* dw) const {
  for (std::size_t j = 0; j < n; ++j)
    if (!std::isfinite(t[j])) throw InvalidInput(str("t[", j, "] = ", t[j], " is not finite"));
  auto run = [&](int, std::size_t begin, std::size_t end) {
    Matrix3d Rj;
    Vector3d wj, dwj;
    for (std::size_t j = begin; j < end; ++j) {
      eval(t[j], Rj, wj, dwj);
      if (R)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) R[9 * j + 3 * r + c] = Rj(r, c);
      if (w)
        for (int r = 0; r < 3; ++r) w[3 * j + r] = wj(r);
      if (dw)
        for (int r = 0; r < 3; ++r) dw[3 * j + r] = dwj(r);
    }
  };
  rvc::detail::for_parts(n >= 2 * kParallelTimes ? rvc::detail::parts_for(n, kParallelTimes) : 1, n, 1, run);
}

}  // namespace rvc::traj

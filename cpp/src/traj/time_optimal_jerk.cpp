// The jerk limit of time_optimal(): the search of the filter width tau, the limits lowered
// where the averaged timing leaves vmax or amax, and, where the window is long against the
// motion, a search over the acceleration of the timing that is averaged.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "rvc/error.hpp"
#include "time_optimal_support.hpp"

namespace rvc::traj::detail {
namespace {

struct Candidate {
  Quintics qs;
  FilteredProfile fp;
  double tau = 0.0, duration = std::numeric_limits<double>::infinity();
};

class Search {
 public:
  Search(const PathReader& path, const Grid& g, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
         const Eigen::VectorXd& jmax)
      : path_(path), g_(g), vmax_(vmax), amax_(amax), jmax_(jmax) {}

  // The jerk-limited timing when the timing that is averaged moves at mu vmax and
  // accelerates at lambda amax at most.
  void run(double lambda, double mu, Candidate& out) {
    const int dof = g_.dof, n = g_.n;
    std::vector<double> v_eff(dof), a_eff(dof);
    for (int j = 0; j < dof; ++j) v_eff[j] = mu * vmax_[j], a_eff[j] = lambda * amax_[j];
    double plo = 0.0, phi = 0.0;  // the last round's bracket of tau
    for (int round = 0;; ++round) {
      topp_ra(g_, v_eff.data(), a_eff.data(), tm_);
      double ratio = 0.0, lo = 0.0, hi = 0.0;  // tau failing (0: none found) and passing (0: none yet)
      int bisections = 4;
      if (phi > 0.0 && plo > 0.0 && attempt(phi, out, ratio) && !attempt(plo, out, ratio)) {
        hi = phi, lo = plo, bisections = 0;  // the limits moved little: the last bracket holds
      } else {
        // From max_j amax_j / jmax_j (the width that turns an acceleration step of amax_j
        // into a ramp at jmax_j): halving while it passes, or doubling until it does. tau
        // stays above 5% of the mean grid interval: the window then spans more than
        // rounding, so s(t) - s(t - tau) keeps its digits.
        const double tau_min = 0.05 * tm_.t[n] / n;
        double tau = phi;
        if (tau == 0.0)
          for (int j = 0; j < dof; ++j) tau = std::max(tau, a_eff[j] / jmax_[j]);
        tau = std::max(tau, tau_min);
        if (attempt(tau, out, ratio)) {
          hi = tau;
          for (int k = 0; k < 3 && lo == 0.0 && 0.5 * hi >= tau_min; ++k)
            (attempt(0.5 * hi, out, ratio) ? hi : lo) = 0.5 * hi;
        } else {
          lo = tau;
          double prev = ratio;
          for (int k = 0; k < 20; ++k) {
            if (attempt(2.0 * lo, out, ratio)) {
              hi = 2.0 * lo;
              break;
            }
            lo *= 2.0;
            if (ratio > 0.95 * prev && k >= 2) break;  // the filter no longer lowers the jerk
            prev = ratio;
          }
        }
      }
      if (hi == 0.0) {
        // The jerk is the path's own (q''' sd^3 and q'' sd sdd), which averaging does not
        // lower: slow down and search again.
        if (round == kCorrections)
          throw Infeasible(
              str("the jerk stays ", ratio, " times jmax for every filter width tried; lower vmax or amax"));
        for (int j = 0; j < dof; ++j) v_eff[j] /= std::cbrt(ratio) * 1.01, a_eff[j] /= std::cbrt(ratio * ratio) * 1.01;
        plo = phi = 0.0;
        continue;
      }
      for (int k = 0; k < bisections && lo > 0.0; ++k) {
        const double mid = 0.5 * (lo + hi);
        (attempt(mid, out, ratio) ? hi : lo) = mid;
      }
      plo = lo, phi = hi;
      ex_.measure(pk_, vmax_, amax_, &jmax_);
      if (ex_.worst <= kTolerance) break;
      if (round == kCorrections) ex_.give_up(vmax_, amax_, &jmax_);
      Excess::lower(ex_.v, v_eff, round);
      Excess::lower(ex_.a, a_eff, round);
    }
    out.tau = phi;
    out.duration = out.qs.breaks.back();
  }

 private:
  // The averaged timing of width tau; true when its jerk is within jmax, and then it is `out`.
  bool attempt(double tau, Candidate& out, double& ratio) {
    filtered_quintics(path_, g_, tm_, tau, trial_.qs, &trial_.fp);
    peaks(trial_.qs, true, trial_pk_);
    ratio = 0.0;
    for (int j = 0; j < g_.dof; ++j) ratio = std::max(ratio, trial_pk_.j[j] / jmax_[j]);
    if (ratio > 1.0 + 0.5 * kTolerance) return false;  // (a width that is exact passes despite rounding)
    std::swap(out.qs, trial_.qs), std::swap(out.fp, trial_.fp), std::swap(pk_, trial_pk_);
    return true;
  }

  const PathReader& path_;
  const Grid& g_;
  const Eigen::VectorXd &vmax_, &amax_, &jmax_;
  GridTiming tm_;
  Candidate trial_;
  Peaks pk_, trial_pk_;
  Excess ex_;
};

}  // namespace

void jerk_limited(const PathReader& path, const Grid& g, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                  const Eigen::VectorXd& jmax, Quintics& out, FilteredProfile& profile) {
  Search search(path, g, vmax, amax, jmax);
  Candidate best, trial;
  search.run(1.0, 1.0, best);
  if (best.tau > 0.2 * best.duration) {
    // The window is long against the motion (jmax small against amax / T): a timing with
    // less acceleration, or less speed, needs a shorter window and may end sooner (on a line,
    // scaling both reaches B&M's double-S when amax is not reached). The duration is
    // minimised over lambda then mu (the timing's shares of amax and vmax) and lambda again,
    // each along 2^-k from the best so far until it stops falling, then by golden sections
    // of its logarithm around the best.
    double scale[2] = {1.0, 1.0};  // lambda, mu of `best`
    auto consider = [&](int axis, double x) {
      double at[2] = {scale[0], scale[1]};
      at[axis] = x;
      try {
        search.run(at[0], at[1], trial);
      } catch (const Infeasible&) {
        return std::numeric_limits<double>::infinity();
      }
      const double d = trial.duration;
      if (d < best.duration) std::swap(best, trial), scale[0] = at[0], scale[1] = at[1];
      return d;
    };
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int axis : {0, 1, 0}) {
      double x = scale[axis];
      for (int k = 0; k < 40; ++k) {
        const double before = best.duration;
        if (!(consider(axis, 0.5 * x) < before)) break;
        x *= 0.5;
      }
      double a = std::log(0.5 * x), b = std::log(std::min(1.0, 2.0 * x));
      double c = b - phi * (b - a), d = a + phi * (b - a);
      double fc = consider(axis, std::exp(c)), fd = consider(axis, std::exp(d));
      for (int k = 0; k < 5; ++k) {
        if (fc < fd)
          b = d, d = c, fd = fc, c = b - phi * (b - a), fc = consider(axis, std::exp(c));
        else
          a = c, c = d, fc = fd, d = a + phi * (b - a), fd = consider(axis, std::exp(d));
      }
    }
  }
  out = std::move(best.qs);
  profile = std::move(best.fp);
}

}  // namespace rvc::traj::detail

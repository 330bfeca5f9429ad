#include "arcverify/solver/certified_max.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>

#include "arcverify/solver/accel_rounding.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {
namespace {

// R(tau) and R'(tau) of the header comment, with a = n theta1, beta = (n-1) theta2, K = 2n-2.
struct CriticalPolynomial {
  int n;
  double a;
  double theta2;
  int K;
  double beta;

  double linear(double tau) const { return a * tau + beta; }
  double r(double tau) const {
    const double c = linear(tau);
    return (n - 1.0) * (n - 2.0) * (a * tau + (n - 3.0) * theta2) +
           2.0 * std::pow(tau, K) * c * c * c;
  }
  double r_prime(double tau) const {
    const double c = linear(tau);
    return (n - 1.0) * (n - 2.0) * a + 2.0 * std::pow(tau, K - 1) * c * c * (K * c + 3.0 * a * tau);
  }
};

void add_if_inside(std::vector<double>& points, double tau) {
  if (std::isfinite(tau) && tau > 0.0 && tau < 1.0) points.push_back(tau);
}

void sort_unique(std::vector<double>& points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
}

// f is monotone on each [breaks[i], breaks[i+1]]: bracket its root there, if any, and append
// both bracket ends (a root lies between them) to `roots`.
template <class F>
void bracket_roots(F f, const std::vector<double>& breaks, std::vector<double>& roots) {
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    double lo = breaks[i];
    double hi = breaks[i + 1];
    double f_lo = f(lo);
    double f_hi = f(hi);
    if (f_lo == 0.0) roots.push_back(lo);
    if (f_hi == 0.0) roots.push_back(hi);
    if (f_lo == 0.0 || f_hi == 0.0 || std::signbit(f_lo) == std::signbit(f_hi)) continue;
    std::uintmax_t max_iter = 200;
    try {
      const auto bracket = boost::math::tools::toms748_solve(
          f, lo, hi, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(53), max_iter);
      lo = bracket.first;
      hi = bracket.second;
    } catch (...) {
      // toms748 refused (it should not with a sign change): bisect to adjacent doubles.
      while (true) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi) break;
        const double f_mid = f(mid);
        if (f_mid == 0.0) {
          lo = hi = mid;
          break;
        }
        if (std::signbit(f_mid) == std::signbit(f_lo)) {
          lo = mid;
          f_lo = f_mid;
        } else {
          hi = mid;
        }
      }
    }
    roots.push_back(lo);
    roots.push_back(hi);
  }
}

}  // namespace

std::vector<double> accel_candidates(int n, ScaledCoefficients k) {
  const double a = n * k.theta1;
  const int K = 2 * n - 2;
  const CriticalPolynomial poly{n, a, k.theta2, K, (n - 1.0) * k.theta2};

  std::vector<double> candidates{0.0, 1.0};
  // Root of P's linear factor: a tau + (n-2) theta2 = 0 (the velocity extremum).
  if (a != 0.0) add_if_inside(candidates, -(n - 2.0) * k.theta2 / a);

  // Roots of R'' = 2 tau^(K-2) c W: c = 0 and the explicit roots of
  // W = (K+2)(K+3) a^2 tau^2 + 2K(K+2) a beta tau + K(K-1) beta^2.
  std::vector<double> breaks_r1{0.0, 1.0};
  if (a != 0.0) {
    const double ratio = poly.beta / a;
    add_if_inside(breaks_r1, -ratio);
    const double center = static_cast<double>(K) * (K + 2.0);
    const double spread = std::sqrt(3.0 * K * (K + 2.0));
    const double denominator = (K + 2.0) * (K + 3.0);
    add_if_inside(breaks_r1, -ratio * (center - spread) / denominator);
    add_if_inside(breaks_r1, -ratio * (center + spread) / denominator);
  }
  sort_unique(breaks_r1);

  std::vector<double> roots_r1;
  bracket_roots([&](double t) { return poly.r_prime(t); }, breaks_r1, roots_r1);

  std::vector<double> breaks_r = breaks_r1;
  breaks_r.insert(breaks_r.end(), roots_r1.begin(), roots_r1.end());
  sort_unique(breaks_r);
  std::vector<double> roots_r;
  bracket_roots([&](double t) { return poly.r(t); }, breaks_r, roots_r);

  candidates.insert(candidates.end(), breaks_r.begin(), breaks_r.end());
  candidates.insert(candidates.end(), roots_r.begin(), roots_r.end());
  sort_unique(candidates);
  return candidates;
}

AccelMax certified_max_accel_ratio(int n, double kappa, ScaledCoefficients k) {
  const auto candidates = accel_candidates(n, k);
  AccelMax best;
  best.candidates = static_cast<int>(candidates.size());
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double ratio = accel_ratio(n, kappa, k, candidates[i]);
    if (i == 0 || ratio > best.ratio) {
      best.ratio = ratio;
      best.tau = candidates[i];
      best_index = i;
    }
  }
  double bound = accel_rounding_bound(n, kappa, k, best.tau, best.ratio, tol::accel_rounding_ulps);
  // A maximum inside a root bracket lies between neighbouring candidates at most
  // tol::root_bracket_width apart; charge the difference of the values at the neighbours.
  for (const std::size_t j : {best_index - 1, best_index + 1}) {
    if (j < candidates.size() &&
        candidates[j] - candidates[best_index] <= tol::root_bracket_width &&
        candidates[best_index] - candidates[j] <= tol::root_bracket_width) {
      bound += std::abs(best.ratio - accel_ratio(n, kappa, k, candidates[j]));
    }
  }
  best.error_bound = bound;
  return best;
}

}  // namespace arcverify

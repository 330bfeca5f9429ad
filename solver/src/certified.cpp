#include "arcverify/solver/certified.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {
namespace {

// The largest feasible theta2 at any single tau bounds the optimum: seed the upper bound from a
// uniform sample (no assumption about which points bind). At least 2n points: the velocity peak
// is about 1/n wide, and a coarser sample can start the rounds so far above the optimum that the
// certified maximum's critical polynomial (its cube of n theta1 tau + (n-1) theta2) overflows.
double sampled_upper_bound(int n, double kap, int samples) {
  samples = std::max(samples, 2 * n);
  double upper = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= samples; ++i) {
    upper = std::min(upper, largest_feasible_theta2_at(n, kap, static_cast<double>(i) / samples));
  }
  return upper;
}

// q, p of docs/design.md §1 for the exact at-rest form at unit theta2 (theta1 = -(n-1)/n theta2 in
// the reals, not a rounded double): with m = n-1 and s = 1-tau, q = m tau^(m-1) s and p = m
// tau^(m-2) (m s - 1). The expanded form n theta1 tau + (n-2) theta2 cancels terms of size n theta2
// near tau = 1, an error of about n ulps; here only m s - 1 cancels, where p is near 0.
struct UnitAtRest {
  double q = 0.0, p = 0.0;
  double p_slack = 0.0;  // bound on the error of p from s and m s - 1, in roundoffs
};
UnitAtRest unit_at_rest(int n, double tau) {
  const double m = n - 1.0;
  const double s = 1.0 - tau;  // exact for tau in [1/2, 1]
  const double w = std::pow(tau, n - 3);
  return {m * w * tau * s, m * w * (m * s - 1.0), std::abs(m * w) * (3.0 * m * s + 1.0)};
}

// The certified maximum of |a|/Phi for the exact at-rest form at theta2, over the candidates of
// certified_max (every critical point bracketed), each evaluated in the factored form above.
// Rounding: q and the power of tau carry at most 6 roundoffs each (the power's own error, the
// products), p as much plus its slack; through sqrt(P^2 + Q^4), first and second order, with
// kappa's own three roundoffs.
AccelMax at_rest_max_accel_ratio(int n, double kap, double theta2) {
  const auto candidates = accel_candidates(n, at_rest_at_end(n, theta2));
  const double u = std::numeric_limits<double>::epsilon();
  AccelMax best;
  best.candidates = static_cast<int>(candidates.size());
  std::vector<double> ratios;
  ratios.reserve(candidates.size());
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const UnitAtRest d = unit_at_rest(n, candidates[i]);
    ratios.push_back(std::hypot(theta2 * d.p, theta2 * theta2 * d.q * d.q) / kap);
    if (i == 0 || ratios[i] > ratios[best_index]) best_index = i;
  }
  const UnitAtRest d = unit_at_rest(n, candidates[best_index]);
  const double big_p = std::abs(theta2 * d.p), big_q = std::abs(theta2 * d.q);
  const double dp = 6 * u * big_p + u * std::abs(theta2) * d.p_slack, dq = 6 * u * big_q;
  best.ratio = ratios[best_index];
  best.tau = candidates[best_index];
  double bound = 8 * u * best.ratio;
  if (best.ratio > 0.0) {
    bound += (big_p * dp + dp * dp + 2 * std::pow(big_q, 3) * dq + 3 * big_q * big_q * dq * dq) /
             (kap * kap * best.ratio);
  }
  // A maximum inside a root bracket: charge the difference of the values at its neighbours.
  for (const std::size_t j : {best_index - 1, best_index + 1}) {
    if (j < candidates.size() && std::abs(candidates[j] - best.tau) <= tol::root_bracket_width) {
      bound += std::abs(best.ratio - ratios[j]);
    }
  }
  best.error_bound = bound;
  return best;
}

// The outcome of the cutting rounds: [lower_lambda2, upper / t_f^(n-1)].
struct Bracket {
  double upper = 0.0;          // theta2 upper end [rad]
  double lower_lambda2 = 0.0;  // lambda2 lower end [rad/s^(n-1)]
  bool certified_lower = false;
};

// Cutting rounds: try a lower end just below the upper bound; if its certified maximum exceeds
// 1, the point where it does gives a smaller upper bound. The lower end is certified as it is
// reported: in lambda2, converted back to theta2.
Bracket cut_to_bracket(const Problem& problem, const CertifiedOptions& options, double upper,
                       CertifiedOptimum& r) {
  const int n = problem.n;
  const double kap = kappa(problem);
  const double tf_power = std::pow(problem.tf, n - 1);
  Bracket b{upper, 0.0, false};
  int widen = 1;
  while (r.rounds < options.max_rounds) {
    ++r.rounds;
    const double trial_lambda2 = b.upper * (1.0 - widen * options.lower_step) / tf_power;
    const double trial = trial_lambda2 * tf_power;
    const AccelMax at_lower = at_rest_max_accel_ratio(n, kap, trial);
    r.evaluations += at_lower.candidates;
    const double cut = largest_feasible_theta2_at(n, kap, at_lower.tau);
    ++r.evaluations;
    if (at_lower.ratio + at_lower.error_bound <= 1.0) {
      // The argmax at a point this close to the optimum is the binding point: its bound is
      // the sharpest upper end.
      b.lower_lambda2 = trial_lambda2;
      b.upper = std::min(b.upper, cut);
      b.certified_lower = true;
      return b;
    }
    if (cut < trial) {
      b.upper = cut;
    } else if (++widen * options.lower_step > tol::certified_interval_width) {
      break;  // only rounding separates trial from the bound, and the interval may not widen
    }
  }
  b.lower_lambda2 = b.upper * (1.0 - widen * options.lower_step) / tf_power;
  return b;
}

// Which points bind at the optimum, found from the candidates, not assumed. Near a flat maximum
// several candidates bind; points closer than tol::binding_cluster form one cluster, named by
// the special point it contains. `where` gets the first point of each cluster.
ActiveBound classify_binding(int n, double kap, double theta2, std::vector<double>& where) {
  const double tau_peak = (n - 2.0) / (n - 1.0);
  const auto optimum = at_rest_at_end(n, theta2);
  std::vector<double> binding_points;
  for (double tau : accel_candidates(n, optimum)) {
    if (accel_ratio(n, kap, optimum, tau) >= 1.0 - tol::binding_point) {
      binding_points.push_back(tau);
    }
  }
  bool at_peak = false, at_end = false, elsewhere = false;
  for (std::size_t i = 0; i < binding_points.size();) {
    std::size_t j = i;
    bool peak = false, end = false;
    for (; j < binding_points.size() &&
           binding_points[j] - binding_points[i] <= tol::binding_cluster * (j - i + 1);
         ++j) {
      const double tau = binding_points[j];
      peak = peak || std::abs(tau - tau_peak) <= tol::binding_tau;
      // For n = 3 the start acceleration |theta''(0)| = 2 lambda2 equals the end deceleration
      // exactly, so t = 0 binds with t = t_f: the same bound, not a new one.
      end = end || tau >= 1.0 - tol::binding_tau || (n == 3 && tau <= tol::binding_tau);
    }
    where.push_back(binding_points[i]);
    at_peak = at_peak || peak;
    at_end = at_end || end;
    elsewhere = elsewhere || (!peak && !end);
    i = j;
  }
  return elsewhere           ? ActiveBound::interior
         : at_peak && at_end ? ActiveBound::both
         : at_peak           ? ActiveBound::velocity_peak
         : at_end            ? ActiveBound::end_deceleration
                             : ActiveBound::unknown;
}

}  // namespace

double largest_feasible_theta2_at(int n, double kap, double tau) {
  // At rest at the end: Q = theta2 q, P = theta2 p with q, p of docs/design.md §1 (the factored
  // form of unit_at_rest). The largest theta2 with theta2^2 p^2 + theta2^4 q^4 <= kappa^2 is sqrt(2
  // kappa^2 / (p^2 + sqrt(p^4 + 4 q^4 kappa^2))): the stable root of the quadratic in theta2^2.
  const UnitAtRest d = unit_at_rest(n, tau);
  const double p2 = d.p * d.p;
  const double denominator = p2 + std::hypot(p2, 2.0 * d.q * d.q * kap);
  if (denominator == 0.0) return std::numeric_limits<double>::infinity();
  return kap * std::sqrt(2.0 / denominator);
}

void validate_options(const CertifiedOptions& options) {
  if (!(options.lower_step > 0.0) || options.lower_step * 4 > tol::certified_interval_width) {
    throw InvalidInput("certified.lower_step must be in (0, " +
                       std::to_string(tol::certified_interval_width / 4) + "]");
  }
  if (options.max_rounds < 1 || options.max_rounds > limits::certified_max_rounds) {
    throw InvalidInput("certified.max_rounds must be in [1, " +
                       std::to_string(limits::certified_max_rounds) + "]");
  }
  if (options.samples < 1 || options.samples > limits::certified_samples) {
    throw InvalidInput("certified.samples must be in [1, " +
                       std::to_string(limits::certified_samples) + "]");
  }
}

CertifiedOptions default_certified_options() {
  return {tol::certified_lower_step, 100, 32};
}

CertifiedOptimum certified(const Problem& problem, const CertifiedOptions& options) {
  validate(problem);
  validate_options(options);
  const int n = problem.n;
  const double kap = kappa(problem);
  CertifiedOptimum r;
  r.evaluations = options.samples;
  const Bracket b =
      cut_to_bracket(problem, options, sampled_upper_bound(n, kap, options.samples), r);
  if (!b.certified_lower) {
    r.failure = "no certified-feasible lower end within " + std::to_string(r.rounds) + " rounds";
  }
  // The point estimate is the upper end: it is the largest feasible theta2 at the binding
  // point, accurate to a few ulps, while the lower end sits a deliberate step below.
  const double tf_power = std::pow(problem.tf, n - 1);
  r.lambda2 = b.upper / tf_power;
  r.lambda1 = -(n - 1.0) / (n * problem.tf) * r.lambda2;
  r.lambda2_interval = std::make_pair(b.lower_lambda2, b.upper / tf_power);
  r.derived = derive(problem, at_rest_at_end(n, b.upper));
  r.s_max = problem.c * b.upper / n;
  r.active_bound = classify_binding(n, kap, b.upper, r.binding_tau);
  return r;
}

}  // namespace arcverify

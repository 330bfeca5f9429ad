#include "arcverify/solver/certified.hpp"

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
// uniform sample (no assumption about which points bind).
double sampled_upper_bound(int n, double kap, int samples) {
  double upper = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= samples; ++i) {
    upper = std::min(upper, largest_feasible_theta2_at(n, kap, static_cast<double>(i) / samples));
  }
  return upper;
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
    const AccelMax at_lower = certified_max_accel_ratio(n, kap, at_rest_at_end(n, trial));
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
  // At rest at the end: Q = theta2 q, P = theta2 p with q, p of DESIGN §1. The largest theta2
  // with theta2^2 p^2 + theta2^4 q^4 <= kappa^2 is sqrt(2 kappa^2 / (p^2 + sqrt(p^4 + 4 q^4
  // kappa^2))): the stable root of the quadratic in theta2^2.
  const auto d = normalized_derivatives(n, at_rest_at_end(n, 1.0), tau);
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

#pragma once
// The certified reference: the true optimum of the two-term problem, without the paper's
// reasoning (docs/design.md §2.4). theta2* = min over tau of the largest feasible theta2 at tau,
// bracketed as [lo, hi] with lo certified feasible on the whole interval.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct CertifiedOptions {
  double lower_step = 0.0;  // relative step below the upper bound for the lower end [-]
  int max_rounds = 0;       // cutting rounds before giving up
  int samples = 0;          // uniform tau samples that seed the upper bound (at least 2n)
};
CertifiedOptions default_certified_options();

namespace limits {
inline constexpr int certified_max_rounds = 1000000;
inline constexpr int certified_samples = 10000000;
}  // namespace limits
// Throws InvalidInput naming the option and its allowed range.
void validate_options(const CertifiedOptions& options);

// The bracket and the point: lambda2 = hi, the largest feasible theta2 at the binding point
// (accurate to a few ulps), s_max = c theta2 / n, the active bound classified from the points
// that bind, derived from the at-rest-at-end coefficients of hi.
struct CertifiedOptimum : TwoTermPoint {
  // [lo, hi] of lambda2* [rad/s^(n-1)]: lo certified feasible on the whole interval (unless
  // `failure`), hi the binding point's bound.
  std::pair<double, double> lambda2_interval;
  std::vector<double> binding_tau;  // the first tau of each cluster of binding points
  long long rounds = 0;             // cutting rounds
  long long evaluations = 0;        // samples, certified-maximum candidates and bounds evaluated
  // Set when no lower end was certified feasible within the rounds: the numbers are then the
  // last bracket, its lower end not certified.
  std::optional<std::string> failure;
};

// Throws InvalidInput for a problem outside the domain (validate) or bad options
// (validate_options); "not found" is `failure`, never an exception.
CertifiedOptimum certified(const Problem& problem, const CertifiedOptions& options);
inline CertifiedOptimum certified(const Problem& problem) {
  return certified(problem, default_certified_options());
}

// Largest theta2 with |a(tau)| <= Phi at one tau, for the at-rest-at-end form (stable form).
double largest_feasible_theta2_at(int n, double kappa, double tau);

}  // namespace arcverify

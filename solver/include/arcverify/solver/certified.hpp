#pragma once
// The certified reference: the true optimum of the two-term problem, without the paper's
// reasoning (DESIGN §1). theta2* = min over tau of the largest feasible theta2 at tau, bracketed
// as [lo, hi] with lo certified feasible on the whole interval.
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

struct CertifiedOptions {
  double lower_step = 0.0;  // relative step below the upper bound for the lower end [-]
  int max_rounds = 0;       // cutting rounds before giving up
  int samples = 0;          // uniform tau samples that seed the upper bound
};
CertifiedOptions default_certified_options();

namespace limits {
inline constexpr int certified_max_rounds = 1000000;
inline constexpr int certified_samples = 10000000;
}  // namespace limits
// Throws InvalidInput naming the option and its allowed range.
void validate_options(const CertifiedOptions& options);

MethodResult certified(const Problem& problem, const CertifiedOptions& options);
inline MethodResult certified(const Problem& problem) {
  return certified(problem, default_certified_options());
}

// Largest theta2 with |a(tau)| <= Phi at one tau, for the at-rest-at-end form (stable form).
double largest_feasible_theta2_at(int n, double kappa, double tau);

}  // namespace arcverify

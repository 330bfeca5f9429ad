#pragma once
// The methods that need no optimizer: the corrected closed form, the formula as printed, and
// the certified reference. Each validates its input and never throws for a valid problem.
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"
#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

// The two bounds of the corrected closed form, in scaled units (theta2 = lambda2 t_f^(n-1)).
struct ClosedFormBounds {
  double velocity_peak = 0.0;     // sqrt(kappa) ((n-1)/(n-2))^(n-2)   (eq. 7b, corrected)
  double end_deceleration = 0.0;  // kappa / (n-1)                     (eq. 7c, corrected)
};
ClosedFormBounds closed_form_bounds(int n, double kappa);

// Eqs. (8a), (8b), (10) with the errata corrected. constant_perturbation is a fault-injection
// switch for `arcverify selftest` only: it scales both bounds' constants by (1 + it).
MethodResult closed_form(const Problem& problem, double constant_perturbation = 0.0);

// Eqs. (8a)-(10) exactly as printed: the second bound is sqrt(Phi/c) (-1/(n-1)) / t_f^(n-3).
MethodResult paper_printed(const Problem& problem);

struct CertifiedOptions {
  double lower_step = 0.0;  // relative step below the upper bound for the lower end [-]
  int max_rounds = 0;       // cutting rounds before giving up
  int samples = 0;          // uniform tau samples that seed the upper bound
};
CertifiedOptions default_certified_options();

// The true optimum of the two-term problem, without the paper's reasoning (DESIGN §1):
// theta2* = min over tau of the largest feasible theta2 at tau, bracketed as [lo, hi] with lo
// certified feasible on the whole interval.
MethodResult certified(const Problem& problem, const CertifiedOptions& options);
inline MethodResult certified(const Problem& problem) {
  return certified(problem, default_certified_options());
}

// Fills the fields every method derives the same way from (lambda1, lambda2): s_max,
// the certified max |a|/Phi and where, v(t_f).
void fill_derived(const Problem& problem, MethodResult& result);

// Largest theta2 with |a(tau)| <= Phi at one tau, for the at-rest-at-end form (stable form).
double largest_feasible_theta2_at(int n, double kappa, double tau);

}  // namespace arcverify

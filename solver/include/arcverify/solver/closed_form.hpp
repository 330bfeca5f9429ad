#pragma once
// The paper's closed form with its errata corrected (eqs. 8a, 8b, 10; docs/design.md §2.1).
#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

// The two bounds of the corrected closed form, in scaled units (theta2 = lambda2 t_f^(n-1)).
struct ClosedFormBounds {
  double velocity_peak = 0.0;     // sqrt(kappa) ((n-1)/(n-2))^(n-2)   (eq. 7b, corrected) [rad]
  double end_deceleration = 0.0;  // kappa / (n-1)                     (eq. 7c, corrected) [rad]
};
ClosedFormBounds closed_form_bounds(int n, double kappa);

// kappa at which the two bounds are equal for degree n: sqrt(kappa) = (n-1) ((n-1)/(n-2))^(n-2)
// [-]. Below it the end deceleration binds, above it the velocity peak.
double switch_kappa(int n);

// Eqs. (8a), (8b), (10) with the errata corrected: s_max = c theta2 / n (eq. 10), the active
// bound the smaller of the two (both within tol::active_bound_tie), derived from the scaled
// coefficients. Throws InvalidInput for a problem outside the domain (validate).
TwoTermPoint closed_form(const Problem& problem);

}  // namespace arcverify

#pragma once
// The rounding model of the certified maximum of |a|/Phi (docs/design.md §2.3), by itself: the
// certified maximum charges it on its own evaluation, and the feasibility check (docs/design.md
// §5) on the numbers it judges.
#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

// A bound on the rounding of the ratio sqrt(P^2 + Q^4) / kappa found at tau: `ulps` units of
// roundoff (machine epsilon) on the summed term magnitudes of P and Q, propagated through
// sqrt(P^2 + Q^4) / kappa, and on the ratio itself [-]. The terms reach n theta2 where P or Q is
// of size theta2, so the bound grows with n.
double accel_rounding_bound(int n, double kappa, ScaledCoefficients scaled, double tau,
                            double ratio, double ulps);

}  // namespace arcverify

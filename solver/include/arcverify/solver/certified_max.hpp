#pragma once
// The certified maximum of |a(t)|/Phi over the whole interval [0, t_f], for any coefficients.
//
// With h(tau) = P^2 + Q^4 and Q' = P, h' = 2 P (P' + 2 Q^3) = 2 P tau^(n-4) R(tau), where
// R(tau) = (n-1)(n-2)(a tau + (n-3) theta2) + 2 tau^(2n-2) (a tau + (n-1) theta2)^3 and
// a = n theta1. R'' = 2 tau^(2n-4) c W with c linear and W quadratic, so the roots of R'' are
// explicit; R' is monotone between them, R monotone between the roots of R', and every root is
// bracketed by a sign change. The candidates (both ends, the root of P, every bracket end at
// every level) contain every critical point of h, so their maximum is the maximum of h.
#include <vector>

#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

struct AccelMax {
  double ratio = 0.0;        // certified max over [0, t_f] of |a|/Phi [-]
  double tau = 0.0;          // where it is reached, t/t_f [-]
  double error_bound = 0.0;  // bound on |true max - ratio| from rounding and root brackets [-]
  int candidates = 0;        // points evaluated
};

AccelMax certified_max_accel_ratio(int n, double kappa, ScaledCoefficients scaled);

// Every critical point of h and both ends (for tests and reports).
std::vector<double> accel_candidates(int n, ScaledCoefficients scaled);

}  // namespace arcverify

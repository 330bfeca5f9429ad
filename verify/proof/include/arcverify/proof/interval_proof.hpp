#pragma once
// A proof, in ball arithmetic (Arb), of the certified reference's interval for the two-term
// problem (docs/design.md §2.5): theta2* is in [theta2(lower), theta2(upper)] because
//   - the at-rest trajectory at the lower end (theta2 = lambda2 t_f^(n-1) and theta1 =
//     -(n-1)/n theta2, both exactly, as balls, its derivatives in the factored form
//     Q = (n-1) theta2 tau^(n-2) (1 - tau)) has max over tau in [0, 1] of P^2 + Q^4 <=
//     kappa^2 (so |a| <= Phi everywhere): [0, 1] is bisected, each piece enclosed directly and
//     by the mean-value form, until every piece's enclosure lies below kappa^2;
//   - at the upper end, P^2 + Q^4 > kappa^2 at one tau in [0, 1] for the at-rest form: the
//     upper end is infeasible and, since both grow with |theta2| at every tau, so is every
//     larger theta2. The end proved may lie a few ulps above the one given (upper_lambda2).
// Nothing here rests on the rounding model of certified_max; every operation is a ball.
#include <string>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct IntervalProof {
  bool lower_feasible = false;    // the lower end's trajectory is feasible on [0, 1]
  bool upper_infeasible = false;  // the upper end proved and every theta2 above it infeasible
  double upper_lambda2 = 0.0;     // the upper end proved: the one given, or a few ulps above
  long long boxes = 0;            // tau intervals enclosed
  std::string failure;            // why a part was not proved, empty when both were
  bool proved() const { return lower_feasible && upper_infeasible; }
};

// Arb's version, for the manifests.
std::string arb_version_string();

// The interval [lower_lambda2, upper_lambda2] of lambda2 [rad/s^(n-1)], and upper_tau [-]: where
// the upper end binds (outside [0, 1] the upper end is not proved).
IntervalProof prove_interval(const Problem& problem, double lower_lambda2, double upper_lambda2,
                             double upper_tau);

}  // namespace arcverify

#pragma once
// The certified maximum of h = P^2 + Q^4 over [0, 1] for any coefficient vector of the general
// polynomial family (docs/design.md §2.9), by Bernstein subdivision: on a piece of [0, 1] the
// Bernstein coefficients of P and Q enclose their ranges, so (max |p_i|)^2 + (max |q_i|)^4 bounds h
// there, and a piece's end values are evaluations. Pieces are split (de Casteljau, halves)
// best bound first until the best bound is within the relative tolerance of the best value.
// Every coefficient carries its rounding bound, grown by each split, so the result is a
// bracket [lower, upper] of the true maximum that rounding cannot break.
#include <Eigen/Dense>

#include "arcverify/solver/general_poly.hpp"

namespace arcverify {

struct GeneralMax {
  double ratio = 0.0;        // sqrt(best h evaluated) / kappa: max |a| / Phi from below [-]
  double upper_ratio = 0.0;  // sqrt(bound on h) / kappa: from above [-]
  double tau = 0.0;          // where the best value is, t / t_f [-]
  long long pieces = 0;      // pieces of [0, 1] examined
};

namespace limits {
inline constexpr long long general_max_pieces = 200000;
}

// Stops at upper <= lower (1 + rel_tol) (in h), where rounding of the Bernstein coefficients
// bounds h no tighter (their conversion from the Legendre basis costs up to C(m-3, (m-3)/2)
// in cancellation: about 1e-10 relative at m = 24 for coefficients of similar size), or after
// limits::general_max_pieces pieces; whichever, [ratio, upper_ratio] contains the true max.
GeneralMax certified_general_max(const GeneralBasis& basis, const Eigen::VectorXd& c, double kappa,
                                 double rel_tol = 1e-12);

// The largest s <= 1 with s c certified feasible (max |a| / Phi <= 1): s = 1 / upper_ratio,
// since s^2 P^2 + s^4 Q^4 <= s^2 h for s <= 1. The lower bound of the scale-into-feasibility
// certificate: basis.distance(s c) is the distance of a feasible trajectory.
double feasibility_scale(const GeneralMax& max);

}  // namespace arcverify

#pragma once
// The physical limit (DESIGN §7): the largest distance of any trajectory at all, not only a
// polynomial, from rest to rest in t_f with |a| <= Phi on the arc. With w = theta' t_f and
// u = w': maximize the integral of w over [0, 1] subject to u^2 + w^4 <= kappa^2,
// w(0) = w(1) = 0. The optimum accelerates on the friction circle, cruises at w = sqrt(kappa)
// if it can, and brakes symmetrically.

namespace arcverify {

// The lemniscate constant Gamma(1/4)^2 / (2 sqrt(2 pi)). On the friction circle (w' =
// sqrt(kappa^2 - w^4)) the normalized time from rest to the cruise speed sqrt(kappa) is
// varpi / (2 sqrt(kappa)) and the distance on the way pi/4; both ways fit in [0, 1], and the
// trajectory cruises, exactly when kappa >= varpi^2.
inline constexpr double lemniscate_constant = 2.62205755429211981046;

// s/c of the physical limit for kappa in [limits::kappa_min, limits::kappa_max]:
//   kappa >= varpi^2: sqrt(kappa) + pi/2 - varpi;
//   kappa <  varpi^2: asin(w_p^2 / kappa), w_p the peak speed, in the well-conditioned form
//                     atan2(sn(u)^2 / 2, cn(u)), u = sqrt(kappa / 2), Jacobi modulus 1/sqrt(2)
//                     (asin(x) loses half the digits as x -> 1 at the switch; cn does not).
double physical_limit_normalized(double kappa);

}  // namespace arcverify

#pragma once
// Every tolerance of arcverify, each named and explained in one line. Every comparison names
// the one it uses, and the reports print them.

namespace arcverify::tol {

// Relative width of the certified reference's interval [lambda2_lo, lambda2_hi].
inline constexpr double certified_interval_width = 1e-12;
// Step below the current upper bound at which the certified reference tries a lower end.
inline constexpr double certified_lower_step = 2.5e-13;
// Relative difference at or below which the two closed-form bounds count as an exact tie.
inline constexpr double active_bound_tie = 4.0 * 2.220446049250313e-16;
// Relative slack within which a point counts as binding (its |a|/Phi reaches 1).
inline constexpr double binding_point = 1e-9;
// Distance in tau = t/t_f within which a binding point is named the velocity peak.
inline constexpr double binding_tau = 1e-6;
// Binding points closer than this in tau are one binding region (a flat maximum).
inline constexpr double binding_cluster = 1e-3;
// Unit roundoffs charged to the summed term magnitudes of P and Q in the certified maximum:
// n theta1, its product with tau, (n-2) theta2 and the sum each round once (<= 2u on the terms),
// the power and the final products round twice more (<= 2u on the result); 4 bounds both.
inline constexpr double accel_rounding_ulps = 4.0;
// Candidates of the certified maximum closer than this in tau are the two ends of one root
// bracket (TOMS 748 stops within a few ulps of tau <= 1): a maximum between them is charged the
// difference of their values.
inline constexpr double root_bracket_width = 1e-14;

// closed_form against certified (docs/design.md §5): relative error of s_max and lambda2.
inline constexpr double closed_form_vs_certified = 1e-12;
// Certified max |a|/Phi of a method's optimum may exceed 1 by this much and still be feasible.
inline constexpr double closed_form_feasibility = 1e-12;

}  // namespace arcverify::tol

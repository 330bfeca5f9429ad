#pragma once
// The tolerances of the checks that are the same for every method, each named and explained in
// one line (the per-method ones are in methods/method_tolerances.hpp). The report prints them.
namespace arcverify::check_tol {

// |v(t_f)| t_f / s_max(certified): the end condition v(t_f) = 0, relative to the distance.
inline constexpr double end_velocity_rel = 1e-9;
// Units of roundoff (machine epsilon) that the end-velocity and feasibility checks charge on the
// summed term magnitudes of v(t_f), P and Q of a two-term result: its coefficients are doubles,
// each the end of a few rounded operations, then scaled and evaluated by the judge, and those
// terms reach n times the value, so at large n rounding alone could pass a tolerance.
inline constexpr double judged_rounding_ulps = 4.0;
// Spread of lambda2 t_f^(n-1) over cases with equal (n, kappa), for the reference and the
// subject: both are exact up to rounding.
inline constexpr double consistency_exact = 1e-12;
// The same spread for an optimizer, as a multiple of its s_max tolerance: two results each
// within the tolerance of the reference may differ by twice it.
inline constexpr double consistency_optimizer_factor = 2.0;
// The best-possible checks (docs/design.md §5) between certified ends: a certified lower end may
// pass a certified upper end only by rounding.
inline constexpr double bound_rounding = 1e-12;
// limit_transcription with N intervals may fall short of the limit by this / N (relative): the
// gap is O(1/N), and this factor leaves room above the largest seen (docs/science.md).
inline constexpr double transcription_gap_factor = 2.0;
// An external candidate's claimed s_max against c theta(t_f) from its own coefficients
// (relative): the same number computed two ways differs by rounding, a few 1e-16.
inline constexpr double claim_rel = 1e-12;

}  // namespace arcverify::check_tol

#pragma once
// The tolerance of each method against the certified reference, each named and explained in one
// line, and the grid's overrides of them. Every comparison names the one it uses, and the
// reports print them.
#include <map>
#include <string>

#include "arcverify/solver/tolerances.hpp"

namespace arcverify {

struct MethodTolerance {
  double s_max_rel = 0.0;    // |s_max - s_max(certified)| / s_max(certified), also lambda1, 2 [-]
  double feasibility = 0.0;  // certified max |a|/Phi - 1 may reach this [-]
};

// Per method. COBYLA, MMA, AUGLAG and ISRES stop on looser criteria than SLSQP and Ipopt.
namespace tol::method {
inline constexpr MethodTolerance closed_form{closed_form_vs_certified, closed_form_feasibility};
// The reference against itself: its own interval width (consistency over equal (n, kappa)).
inline constexpr MethodTolerance certified{certified_interval_width, closed_form_feasibility};
inline constexpr MethodTolerance ipopt{1e-8, 1e-9};
inline constexpr MethodTolerance nlopt_slsqp{1e-8, 1e-9};
inline constexpr MethodTolerance nlopt_cobyla{1e-7, 1e-8};
inline constexpr MethodTolerance nlopt_mma{1e-7, 1e-7};
inline constexpr MethodTolerance nlopt_auglag{1e-7, 1e-8};
// Global and stochastic on a fixed budget of evaluations: a percent, not digits.
inline constexpr MethodTolerance nlopt_isres{1e-2, 1e-6};
// The best-possible methods solve other problems: s_max_rel is the relative width their bracket
// (or, for the limit, its agreement with the closed form) may reach; the bound checks use it.
inline constexpr MethodTolerance general_poly{1e-6, 1e-9};
inline constexpr MethodTolerance physical_limit{1e-12, 0.0};
// Its s_max_rel is unused: the transcription's own gap bound is check_tol::transcription_gap.
inline constexpr MethodTolerance limit_transcription{1e-12, 0.0};
}  // namespace tol::method

// A grid's [tolerances.METHOD]; 0 keeps the method's own value.
struct ToleranceOverride {
  double s_max_rel = 0.0;
  double feasibility = 0.0;
};
using ToleranceOverrides = std::map<std::string, ToleranceOverride>;

// The method's tolerance with the grid's override applied; zeros for a method that has none
// (paper_printed: its numbers are expected to differ).
MethodTolerance effective_tolerance(const std::string& method, const ToleranceOverrides& overrides);

}  // namespace arcverify

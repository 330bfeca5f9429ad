#pragma once
// Internal to the hunt: a finding reduced to the simplest case that still earns the same flag
// kind (docs/design.md §4.10): n as small as possible, then kappa, t_f and c (Phi follows) with
// the fewest significant digits, 1, 2, 5 x 10^k first; every step re-judged, at most
// hunt_limits::shrink_evaluations of them.
#include <string>

#include "evaluator.hpp"

namespace arcverify::detail {

HuntCase shrink_case(const HuntBox& box, Evaluator& evaluator, const std::string& method,
                     const std::string& kind, HuntCase found, double& badness);

}  // namespace arcverify::detail

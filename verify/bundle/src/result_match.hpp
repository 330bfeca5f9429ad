#pragma once
// Internal to reproduce: one recorded result line against the line made here for the same
// (case, method). wall_time_s is never compared (nor the order of an object's keys); every other
// field is judged by its rule:
//   lambda1, lambda2, s_max, lambda2_interval, s_bracket, example_s_max, claimed_s_max:
//       relative, by the method's s_max_rel (methods/method_tolerances.hpp)
//   max_accel_ratio: absolute, by the method's feasibility
//   end_velocity: |change| t_f / |s_max|, by check_tol::end_velocity_rel
//   message, iterations, evaluations, exchange_rounds, nodes, max_accel_at: listed, not judged
//     (how a method got there, not what it found)
//   anything else (status, active_bound, options, proved, the case, fields unknown here): equal
#include <string>

#include "arcverify/bundle/reproduce.hpp"
#include "arcverify/methods/method_tolerances.hpp"

namespace arcverify::bundle::detail {

// Both lines parsed as JSON objects (the caller's scan has read them once already); the fields
// are compared as the JSON holds them, and what a rule needs of the recorded line (its case,
// method, t_f, s_max) is read by verify/results' reader. Throws InvalidInput for a line that is
// not a result line.
ResultDifference match_results(const Json& recorded, const Json& now,
                               const MethodTolerance& tolerance);

// "s_max_rel = 1e-08, feasibility = 1e-09 (ipopt's)": a method's tolerance as the report names it.
std::string tolerance_name(const std::string& method, const MethodTolerance& tolerance);

}  // namespace arcverify::bundle::detail

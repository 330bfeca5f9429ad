#pragma once
// What every method derives the same way from its coefficients: s_max, the certified max
// |a|/Phi and where it is reached, v(t_f). One definition, so that no method judges itself.
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"
#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

// From result.lambda1 and result.lambda2.
void fill_derived(const Problem& problem, MethodResult& result);
// From scaled coefficients (no round trip through the raw powers of t_f).
void fill_derived(const Problem& problem, ScaledCoefficients scaled, MethodResult& result);

// A result for input outside the domain: status invalid, the message, every number absent.
MethodResult invalid_result(const std::string& method, const InvalidInput& error);

}  // namespace arcverify

#include "arcverify/solver/derived.hpp"

#include "arcverify/solver/certified_max.hpp"

namespace arcverify {

void fill_derived(const Problem& problem, ScaledCoefficients k, MethodResult& r) {
  const double kap = kappa(problem);
  const auto max = certified_max_accel_ratio(problem.n, kap, k);
  r.max_accel_ratio = max.ratio;
  r.max_accel_at = max.tau * problem.tf;
  const auto end = normalized_derivatives(problem.n, k, 1.0);
  r.end_velocity = problem.c * end.q / problem.tf;
  r.s_max = problem.c * (k.theta1 + k.theta2);
}

void fill_derived(const Problem& problem, MethodResult& result) {
  fill_derived(problem, scale(problem, {result.lambda1, result.lambda2}), result);
}

MethodResult invalid_result(const std::string& method, const InvalidInput& error) {
  MethodResult r;
  r.method = method;
  r.status = Status::invalid;
  r.message = error.what();
  clear_numbers(r);
  return r;
}

}  // namespace arcverify

#include "arcverify/solver/derived.hpp"

namespace arcverify {

Derived derive(const Problem& problem, ScaledCoefficients k) {
  Derived d;
  d.max_accel = certified_max_accel_ratio(problem.n, kappa(problem), k);
  d.max_accel_at = d.max_accel.tau * problem.tf;
  const auto end = normalized_derivatives(problem.n, k, 1.0);
  d.end_velocity = problem.c * end.q / problem.tf;
  d.distance = problem.c * (k.theta1 + k.theta2);
  return d;
}

Derived derive(const Problem& problem, Coefficients coefficients) {
  return derive(problem, scale(problem, coefficients));
}

}  // namespace arcverify

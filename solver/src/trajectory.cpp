#include "arcverify/solver/trajectory.hpp"

#include <cmath>

namespace arcverify {

ScaledCoefficients scale(const Problem& problem, Coefficients k) {
  return {k.lambda1 * std::pow(problem.tf, problem.n),
          k.lambda2 * std::pow(problem.tf, problem.n - 1)};
}

Coefficients unscale(const Problem& problem, ScaledCoefficients k) {
  return {k.theta1 / std::pow(problem.tf, problem.n),
          k.theta2 / std::pow(problem.tf, problem.n - 1)};
}

ScaledCoefficients at_rest_at_end(int n, double theta2) {
  return {-(n - 1.0) / n * theta2, theta2};
}

NormalizedDerivatives normalized_derivatives(int n, ScaledCoefficients k, double tau) {
  const double a = n * k.theta1;
  // Q = tau^(n-2) (n theta1 tau + (n-1) theta2), P = (n-1) tau^(n-3) (n theta1 tau + (n-2) theta2)
  return {std::pow(tau, n - 2) * (a * tau + (n - 1) * k.theta2),
          (n - 1) * std::pow(tau, n - 3) * (a * tau + (n - 2) * k.theta2)};
}

double accel_ratio(int n, double kappa, ScaledCoefficients k, double tau) {
  const auto d = normalized_derivatives(n, k, tau);
  return std::hypot(d.p, d.q * d.q) / kappa;
}

State evaluate(const Problem& problem, Coefficients coefficients, double t) {
  const int n = problem.n;
  const double tf = problem.tf;
  const auto k = scale(problem, coefficients);
  const double tau = t / tf;
  const auto d = normalized_derivatives(n, k, tau);
  State s;
  s.t = t;
  s.theta = std::pow(tau, n - 1) * (k.theta1 * tau + k.theta2);
  s.theta_dot = d.q / tf;
  s.theta_ddot = d.p / (tf * tf);
  s.s = problem.c * s.theta;
  s.v = problem.c * s.theta_dot;
  s.a_t = problem.c * s.theta_ddot;
  s.a_c = s.v * s.v / problem.c;
  s.a = std::hypot(s.a_t, s.a_c);
  return s;
}

std::vector<State> sample_profile(const Problem& problem, Coefficients coefficients, int count) {
  std::vector<State> out;
  if (count < 2) count = 2;
  out.reserve(count);
  for (int i = 0; i < count; ++i) {
    // The last sample is t_f exactly, not a rounded sum.
    const double t = i + 1 == count ? problem.tf : problem.tf * i / (count - 1);
    out.push_back(evaluate(problem, coefficients, t));
  }
  return out;
}

}  // namespace arcverify

#pragma once
// Trajectory evaluation for any coefficients, raw and in the normalized form of docs/design.md §1.
#include <vector>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

// Raw coefficients of theta(t) = lambda1 t^n + lambda2 t^(n-1).
struct Coefficients {
  double lambda1 = 0.0;  // [rad/s^n]
  double lambda2 = 0.0;  // [rad/s^(n-1)]
};

// Scaled coefficients: theta(tau) = theta1 tau^n + theta2 tau^(n-1), tau = t/t_f.
struct ScaledCoefficients {
  double theta1 = 0.0;  // lambda1 t_f^n [rad]
  double theta2 = 0.0;  // lambda2 t_f^(n-1) [rad]
};

ScaledCoefficients scale(const Problem& problem, Coefficients coefficients);
Coefficients unscale(const Problem& problem, ScaledCoefficients scaled);

// The optimum's form: v(t_f) = 0 fixes theta1 = -(n-1)/n theta2 (eq. 6a).
ScaledCoefficients at_rest_at_end(int n, double theta2);

// Everything the paper plots, at one instant.
struct State {
  double t = 0.0;           // time [s]
  double theta = 0.0;       // angle [rad]
  double theta_dot = 0.0;   // [rad/s]
  double theta_ddot = 0.0;  // [rad/s^2]
  double s = 0.0;           // distance along the arc, c theta [m]
  double v = 0.0;           // speed, c theta' [m/s]
  double a_t = 0.0;         // tangential acceleration, c theta'' [m/s^2]
  double a_c = 0.0;         // centripetal acceleration, v^2/c [m/s^2]
  double a = 0.0;           // |a| = sqrt(a_t^2 + a_c^2) [m/s^2]
};

State evaluate(const Problem& problem, Coefficients coefficients, double t);
// count >= 2 states at equally spaced times from 0 to t_f inclusive.
std::vector<State> sample_profile(const Problem& problem, Coefficients coefficients, int count);

// Normalized derivatives at tau in [0, 1] (docs/design.md §1): Q = theta' t_f, P = theta'' t_f^2.
struct NormalizedDerivatives {
  double q = 0.0;  // theta' t_f [rad]
  double p = 0.0;  // theta'' t_f^2 [rad]
};
NormalizedDerivatives normalized_derivatives(int n, ScaledCoefficients scaled, double tau);

// |a|/Phi at tau: sqrt(P^2 + Q^4) / kappa.
double accel_ratio(int n, double kappa, ScaledCoefficients scaled, double tau);

}  // namespace arcverify

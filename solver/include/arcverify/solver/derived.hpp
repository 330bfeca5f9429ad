#pragma once
// What every method derives the same way from its coefficients: s(t_f), the certified max
// |a|/Phi and where it is reached, v(t_f). One definition, so that no method judges itself.
// And the point a two-term method returns: its coefficients, its s_max, its active bound and
// what derives from them.
#include "arcverify/solver/active_bound.hpp"
#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

struct Derived {
  double distance = 0.0;      // s(t_f) = c (theta1 + theta2) [m]
  AccelMax max_accel;         // certified max over [0, t_f] of |a|/Phi, tau, error bound
  double max_accel_at = 0.0;  // where it is reached, max_accel.tau t_f [s]
  double end_velocity = 0.0;  // v(t_f) [m/s]
};

Derived derive(const Problem& problem, ScaledCoefficients scaled);
// Through scale(): the raw coefficients as a method reports them.
Derived derive(const Problem& problem, Coefficients coefficients);

// A two-term optimum theta = lambda1 t^n + lambda2 t^(n-1), as a method finds it.
struct TwoTermPoint {
  double lambda1 = 0.0;  // [rad/s^n]
  double lambda2 = 0.0;  // [rad/s^(n-1)]
  double s_max = 0.0;    // s(t_f) by the method's own formula [m]
  ActiveBound active_bound = ActiveBound::unknown;
  Derived derived;  // of (lambda1, lambda2), or of the scaled coefficients the method holds
};

}  // namespace arcverify

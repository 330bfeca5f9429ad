#include "arcverify/solver/accel_rounding.hpp"

#include <cmath>
#include <limits>

namespace arcverify {

double accel_rounding_bound(int n, double kappa, ScaledCoefficients k, double tau, double ratio,
                            double ulps) {
  // P and Q are each a power times a linear factor whose terms may cancel; charge `ulps` units
  // of roundoff to the sum of the terms' magnitudes, then propagate through sqrt(P^2 + Q^4):
  // d <= |dP| + 2 |Q| |dQ|.
  const double u = ulps * std::numeric_limits<double>::epsilon();
  const double a = n * k.theta1;
  const double p_terms =
      (n - 1.0) * std::pow(tau, n - 3) * (std::abs(a * tau) + (n - 2.0) * std::abs(k.theta2));
  const double q_terms =
      std::pow(tau, n - 2) * (std::abs(a * tau) + (n - 1.0) * std::abs(k.theta2));
  const double q = normalized_derivatives(n, k, tau).q;
  return (u * p_terms + 2.0 * std::abs(q) * u * q_terms) / kappa + u * ratio;
}

}  // namespace arcverify

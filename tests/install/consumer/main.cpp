// The paper's example (t_f = 5 s, Phi = 1 m/s^2, c = 1 m, n = 5: kappa = 25, end-deceleration
// bound active) through the installed certified reference: s_max = c theta2 / n with
// theta2 = kappa / (n - 1) = 6.25, so 1.25 m exactly (hand-derived). Exit 0 when it agrees to
// 1e-12 relative and its lower end is certified feasible, 1 otherwise.
#include <cmath>
#include <cstdio>

#include "arcverify/solver/certified.hpp"

int main() {
  const arcverify::Problem example{5, 5.0, 1.0, 1.0};
  const arcverify::CertifiedOptimum r = arcverify::certified(example);
  const double expected = 1.25;  // [m]
  const double rel = std::abs(r.s_max - expected) / expected;
  std::printf("certified s_max = %.17g m (expected %.17g, rel. diff %.2e), %s\n", r.s_max, expected,
              rel, r.failure ? r.failure->c_str() : "lower end certified");
  return !r.failure && rel <= 1e-12 ? 0 : 1;
}

#pragma once
// Random problems for the seeded families of the tests and the soak (no test framework here).
#include <cmath>
#include <random>

#include "arcverify/solver/problem.hpp"

namespace arcverify::test {

inline double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

// A valid problem with n in [n_lo, n_hi] and kappa log-uniform in [kappa_lo, kappa_hi]; invalid
// draws are redrawn, and the count of redraws is reported.
inline Problem random_problem(std::mt19937_64& rng, int n_lo, int n_hi, double kappa_lo,
                              double kappa_hi, int* redraws = nullptr) {
  std::uniform_int_distribution<int> degree(n_lo, n_hi);
  for (;;) {
    Problem p;
    p.n = degree(rng);
    const double k = log_uniform(rng, kappa_lo, kappa_hi);
    p.tf = log_uniform(rng, 0.2, 5.0);
    p.c = log_uniform(rng, 0.1, 10.0);
    p.phi = k * p.c / (p.tf * p.tf);
    try {
      validate(p);
      return p;
    } catch (const InvalidInput&) {
      if (redraws) ++*redraws;
    }
  }
}

}  // namespace arcverify::test

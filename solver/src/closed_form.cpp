#include "arcverify/solver/closed_form.hpp"

#include <cmath>

#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {

ClosedFormBounds closed_form_bounds(int n, double kap) {
  return {std::sqrt(kap) * std::pow((n - 1.0) / (n - 2.0), n - 2), kap / (n - 1.0)};
}

double switch_kappa(int n) {
  const double root = (n - 1.0) * std::pow((n - 1.0) / (n - 2.0), n - 2);
  return root * root;
}

TwoTermPoint closed_form(const Problem& problem) {
  validate(problem);
  const int n = problem.n;
  const auto bounds = closed_form_bounds(n, kappa(problem));
  TwoTermPoint r;
  const double theta2 = std::min(bounds.velocity_peak, bounds.end_deceleration);  // eq. (8a)
  const double gap = std::abs(bounds.velocity_peak - bounds.end_deceleration) / theta2;
  r.active_bound = gap <= tol::active_bound_tie                     ? ActiveBound::both
                   : bounds.velocity_peak < bounds.end_deceleration ? ActiveBound::velocity_peak
                                                                    : ActiveBound::end_deceleration;
  r.lambda2 = theta2 / std::pow(problem.tf, n - 1);
  r.lambda1 = -(n - 1.0) / (n * problem.tf) * r.lambda2;  // eq. (8b)
  r.derived = derive(problem, at_rest_at_end(n, theta2));
  r.s_max = problem.c * theta2 / n;  // eq. (10): c lambda2 t_f^(n-1) / n
  return r;
}

}  // namespace arcverify

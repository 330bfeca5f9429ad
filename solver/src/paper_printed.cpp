#include "arcverify/solver/paper_printed.hpp"

#include <cmath>

#include "arcverify/solver/derived.hpp"

namespace arcverify {
namespace {

// The printed examples (eqs. 12, 16, 19) use |phi c^-1 / (-(n-1) tf^(n-3))| and print
// s(t) = theta(t), without the factor c.
std::optional<double> printed_example_s_max(const Problem& problem) {
  const double tf = problem.tf;
  const double root = std::sqrt(problem.phi / problem.c);
  if (problem.n == 3) {
    const double l2 = std::min(std::abs(2.0 * root / tf), std::abs(problem.phi / problem.c / -2.0));
    return (-(2.0 / (3.0 * tf)) * std::pow(tf, 3) + tf * tf) * l2;  // eq. (12)
  }
  if (problem.n == 4) {
    const double l2 = std::min(std::abs(9.0 / 4.0 * root / (tf * tf)),
                               std::abs(problem.phi / problem.c / (-3.0 * tf)));
    return (-(3.0 / (4.0 * tf)) * std::pow(tf, 4) + std::pow(tf, 3)) * l2;  // eq. (16)
  }
  if (problem.n == 5) {
    const double l2 = std::min(std::pow(4.0 / 3.0, 3) * root / std::pow(tf, 3),
                               std::abs(problem.phi / problem.c / (-4.0 * tf * tf)));
    return (-(4.0 / (5.0 * tf)) * std::pow(tf, 5) + std::pow(tf, 4)) * l2;  // eq. (19)
  }
  return std::nullopt;
}

}  // namespace

PrintedForm paper_printed(const Problem& problem) {
  validate(problem);
  const int n = problem.n;
  const double tf = problem.tf;
  const double root = std::sqrt(problem.phi / problem.c);  // Phi^(1/2) c^(-1/2)
  // Eq. (8a) as printed.
  const double first = root / std::pow(tf, n - 2) * std::pow((n - 1.0) / (n - 2.0), n - 2);
  const double second = root * (-1.0 / (n - 1.0)) / std::pow(tf, n - 3);
  PrintedForm r;
  r.lambda2 = std::min(first, second);
  r.lambda1 = -(n - 1.0) / (n * tf) * r.lambda2;  // eq. (8b) as printed
  r.active_bound = second < first ? ActiveBound::end_deceleration : ActiveBound::velocity_peak;
  r.derived = derive(problem, Coefficients{r.lambda1, r.lambda2});
  r.s_max = problem.c * std::pow(tf, n - 1) * r.lambda2 / n;  // eq. (10) as printed
  r.example_s_max = printed_example_s_max(problem);
  return r;
}

}  // namespace arcverify

#pragma once
// The problem of the paper (its eq. 6) and its validation.
#include <stdexcept>
#include <string>

namespace arcverify {

// A point robot on an arc, starting at rest, theta(t) = lambda1 t^n + lambda2 t^(n-1).
struct Problem {
  int n = 3;         // polynomial degree [-], integer >= 3
  double tf = 1.0;   // final time t_f [s]
  double phi = 1.0;  // acceleration limit Phi on |a| = |a_t + a_c| [m/s^2]
  double c = 1.0;    // arc radius [m]
};

// Thrown for input outside the domain; what() names the value and what is allowed.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace limits {
// n up to this keeps every integer coefficient product (up to (n-1)^4) exact in a double.
inline constexpr int n_max = 5000;
// kappa must keep kappa^2 (the right side of the normalized constraint) a normal double.
inline constexpr double kappa_min = 1e-150;
inline constexpr double kappa_max = 1e150;
// t_f^n, lambda1, lambda2 and s_max must stay within this of 1 (normal doubles, with room for
// the factors the methods multiply them by).
inline constexpr double magnitude_min = 1e-290;
inline constexpr double magnitude_max = 1e290;
}  // namespace limits

// n as given on a command line or in a file: must be an integer in [3, limits::n_max].
int checked_degree(double n);

// Throws InvalidInput unless n, t_f, Phi, c are in the domain (see limits).
void validate(const Problem& problem);

// kappa = Phi t_f^2 / c [-]: with n it fixes the normalized optimum (docs/design.md §1).
double kappa(const Problem& problem);

}  // namespace arcverify

#include "arcverify/solver/problem.hpp"

#include <cmath>
#include <sstream>

namespace arcverify {
namespace {

std::string show(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void require_positive_finite(const char* name, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InvalidInput(std::string(name) + " must be finite and > 0, got " + show(value));
  }
}

// log10 of a magnitude must stay inside [magnitude_min, magnitude_max].
void require_magnitude(const std::string& what, double log10_value, const Problem& p) {
  const double lo = std::log10(limits::magnitude_min);
  const double hi = std::log10(limits::magnitude_max);
  if (log10_value < lo || log10_value > hi) {
    throw InvalidInput(what + " = 1e" + show(std::round(log10_value)) + " for n = " +
                       std::to_string(p.n) + ", tf = " + show(p.tf) + ", phi = " + show(p.phi) +
                       ", c = " + show(p.c) + " is outside the double-precision domain [" +
                       show(limits::magnitude_min) + ", " + show(limits::magnitude_max) + "]");
  }
}

}  // namespace

int checked_degree(double n) {
  if (!std::isfinite(n) || n != std::floor(n) || n < 3 || n > limits::n_max) {
    throw InvalidInput("n must be an integer in [3, " + std::to_string(limits::n_max) + "], got " +
                       show(n));
  }
  return static_cast<int>(n);
}

double kappa(const Problem& problem) {
  // phi tf tf / c on the mantissas (each in [0.5, 1): no product or quotient can overflow or
  // underflow), the binary exponents added apart. Scaling by powers of two is exact, so wherever
  // the plain expression stays within the normal range the two round alike, bit for bit.
  int e_phi = 0;
  int e_tf = 0;
  int e_c = 0;
  const double m_phi = std::frexp(problem.phi, &e_phi);
  const double m_tf = std::frexp(problem.tf, &e_tf);
  const double m_c = std::frexp(problem.c, &e_c);
  return std::ldexp(m_phi * m_tf * m_tf / m_c, e_phi + 2 * e_tf - e_c);
}

void validate(const Problem& p) {
  checked_degree(p.n);
  require_positive_finite("tf", p.tf);
  require_positive_finite("phi", p.phi);
  require_positive_finite("c", p.c);

  // Work in logarithms: the raw quantities are what may overflow.
  const double log_tf = std::log10(p.tf);
  const double log_kappa = std::log10(p.phi) + 2.0 * log_tf - std::log10(p.c);
  if (log_kappa < std::log10(limits::kappa_min) || log_kappa > std::log10(limits::kappa_max)) {
    throw InvalidInput("kappa = phi*tf^2/c = 1e" + show(std::round(log_kappa)) + " is outside [" +
                       show(limits::kappa_min) + ", " + show(limits::kappa_max) +
                       "], where kappa^2 stays a normal double");
  }
  const int n = p.n;
  require_magnitude("tf^n", n * log_tf, p);
  // The optimum's scale theta2* = min(sqrt(kappa) ((n-1)/(n-2))^(n-2), kappa/(n-1)); the true
  // optimum is within a factor e of the first and equal to or below the second.
  const double log_theta = std::min(0.5 * log_kappa + (n - 2) * std::log10((n - 1.0) / (n - 2.0)),
                                    log_kappa - std::log10(n - 1.0));
  const double log_lambda2 = log_theta - (n - 1) * log_tf;
  require_magnitude("lambda2", log_lambda2, p);
  require_magnitude("lambda1", log_lambda2 + std::log10((n - 1.0) / n) - log_tf, p);
  require_magnitude("s_max", std::log10(p.c) + log_theta - std::log10(n), p);
}

}  // namespace arcverify

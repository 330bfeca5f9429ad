// The problem validator against an oracle in logarithms (docs/design.md §1), over the whole
// double range: n, t_f, Phi and c are the input's raw bits. Where every limit of the oracle is
// met or missed by a margin, validate() must agree with it; wherever validate() takes a problem,
// kappa is finite, normal and the oracle's value, and the closed form answers in finite numbers.
// Anything else aborts, and libFuzzer keeps the input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/problem.hpp"

namespace {

using arcverify::Problem;
namespace limits = arcverify::limits;

// Oracle limits met or missed by less than this (in log10, long double) are left undecided:
// the validator's own logarithms round.
constexpr long double margin = 1e-9L;

double read_double(const std::uint8_t* data) {
  double v = 0.0;
  std::memcpy(&v, data, sizeof v);
  return v;
}

// +1: inside [lo, hi] by the margin; -1: outside by it; 0: too close to tell.
int side(long double value, long double lo, long double hi) {
  if (value >= lo + margin && value <= hi - margin) return 1;
  if (value < lo - margin || value > hi + margin) return -1;
  return 0;
}

// The oracle's verdict on the limits after n and the signs: every magnitude of
// limits:: in long double logarithms; 0 where one is too close to tell.
int oracle(const Problem& p, long double& log_kappa) {
  const long double n = p.n;
  const long double log_tf = std::log10(static_cast<long double>(p.tf));
  log_kappa = std::log10(static_cast<long double>(p.phi)) + 2 * log_tf -
              std::log10(static_cast<long double>(p.c));
  const long double lo = std::log10(static_cast<long double>(limits::magnitude_min));
  const long double hi = std::log10(static_cast<long double>(limits::magnitude_max));
  const long double theta = std::min(0.5L * log_kappa + (n - 2) * std::log10((n - 1) / (n - 2)),
                                     log_kappa - std::log10(n - 1));
  const long double lambda2 = theta - (n - 1) * log_tf;
  const int sides[] = {
      side(log_kappa, std::log10(static_cast<long double>(limits::kappa_min)),
           std::log10(static_cast<long double>(limits::kappa_max))),
      side(n * log_tf, lo, hi), side(lambda2, lo, hi),
      side(lambda2 + std::log10((n - 1) / n) - log_tf, lo, hi),
      side(std::log10(static_cast<long double>(p.c)) + theta - std::log10(n), lo, hi)};
  int verdict = 1;
  for (const int s : sides) {
    if (s < 0) return -1;
    if (s == 0) verdict = 0;
  }
  return verdict;
}

bool validates(const Problem& p) {
  try {
    arcverify::validate(p);
    return true;
  } catch (const arcverify::InvalidInput&) {
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4 * sizeof(double)) return 0;
  const double n = read_double(data);
  Problem p;
  p.tf = read_double(data + 8);
  p.phi = read_double(data + 16);
  p.c = read_double(data + 24);
  try {
    p.n = arcverify::checked_degree(n);
  } catch (const arcverify::InvalidInput&) {
    if (std::isfinite(n) && n == std::floor(n) && n >= 3 && n <= limits::n_max) std::abort();
    return 0;
  }
  const bool positive = std::isfinite(p.tf) && p.tf > 0 && std::isfinite(p.phi) && p.phi > 0 &&
                        std::isfinite(p.c) && p.c > 0;
  const bool valid = validates(p);
  if (!positive) {
    if (valid) std::abort();
    return 0;
  }
  long double log_kappa = 0;
  const int expected = oracle(p, log_kappa);
  if (expected != 0 && valid != (expected > 0)) std::abort();
  if (!valid) return 0;
  const double k = arcverify::kappa(p);
  if (!std::isnormal(k)) std::abort();
  if (std::abs(std::log10(static_cast<long double>(k)) - log_kappa) > 1e-12L) std::abort();
  const auto point = arcverify::closed_form(p);
  if (!std::isfinite(point.lambda1) || !std::isfinite(point.lambda2) ||
      !std::isfinite(point.s_max) || !std::isfinite(point.derived.max_accel.ratio)) {
    std::abort();
  }
  return 0;
}

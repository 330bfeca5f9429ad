#include "general_ball.hpp"

#include <cmath>
#include <limits>

namespace arcverify::detail {

Ball general_kappa_squared(const Problem& p, slong prec) {
  Ball k;
  arb_set_d(k.get(), p.tf);
  arb_mul(k.get(), k.get(), k.get(), prec);
  Ball phi(p.phi), c(p.c);
  arb_mul(k.get(), k.get(), phi.get(), prec);
  arb_div(k.get(), k.get(), c.get(), prec);
  arb_mul(k.get(), k.get(), k.get(), prec);
  return k;
}

double shifted_legendre_coefficient(int k, int j) {
  // C(k, j) C(k + j, j), each built exactly in integers (< 2^53 for k <= 21).
  long long a = 1, b = 1;
  for (int i = 1; i <= j; ++i) {
    a = a * (k - j + i) / i;
    b = b * (k + i) / i;
  }
  const double value = static_cast<double>(a) * static_cast<double>(b);
  return (k + j) % 2 == 0 ? value : -value;
}

double upper_double(const Ball& x) {
  if (!arb_is_finite(x.get())) return std::numeric_limits<double>::infinity();
  arf_t u;
  arf_init(u);
  arb_get_ubound_arf(u, x.get(), 64);
  const double d = arf_get_d(u, ARF_RND_CEIL);  // toward +inf (RND_UP is away from 0)
  arf_clear(u);
  return d;
}

double lower_double(const Ball& x) {
  if (!arb_is_finite(x.get())) return -std::numeric_limits<double>::infinity();
  arf_t l;
  arf_init(l);
  arb_get_lbound_arf(l, x.get(), 64);
  const double d = arf_get_d(l, ARF_RND_FLOOR);  // toward -inf
  arf_clear(l);
  return d;
}

}  // namespace arcverify::detail

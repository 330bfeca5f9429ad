#include "ball.hpp"

#include <limits>

namespace arcverify::detail {

Ball operator+(const Ball& a, const Ball& b) {
  return add(a, b, ball_precision);
}

Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.get(), a.get(), b.get(), ball_precision);
  return r;
}

Ball operator*(const Ball& a, const Ball& b) {
  return mul(a, b, ball_precision);
}

Ball operator*(const Ball& a, long k) {
  Ball r;
  arb_mul_si(r.get(), a.get(), k, ball_precision);
  return r;
}

Ball operator/(const Ball& a, long k) {
  Ball r;
  arb_div_si(r.get(), a.get(), k, ball_precision);
  return r;
}

Ball power(const Ball& base, unsigned long exponent) {
  Ball r;
  arb_pow_ui(r.get(), base.get(), exponent, ball_precision);
  return r;
}

Ball interval(double lo, double hi) {
  arf_t a, b;
  arf_init(a);
  arf_init(b);
  arf_set_d(a, lo);
  arf_set_d(b, hi);
  Ball r;
  arb_set_interval_arf(r.get(), a, b, ball_precision);
  arf_clear(a);
  arf_clear(b);
  return r;
}

bool certainly_le(const Ball& a, const Ball& b) {
  return arb_le(a.get(), b.get()) != 0;
}

bool certainly_gt(const Ball& a, const Ball& b) {
  return arb_gt(a.get(), b.get()) != 0;
}

Ball mul(const Ball& a, const Ball& b, slong prec) {
  Ball r;
  arb_mul(r.get(), a.get(), b.get(), prec);
  return r;
}

Ball add(const Ball& a, const Ball& b, slong prec) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), prec);
  return r;
}

Ball sq(const Ball& a, slong prec) {
  return mul(a, a, prec);
}

Ball absolute(const Ball& a) {
  Ball r;
  arb_abs(r.get(), a.get());
  return r;
}

Ball kappa_squared(const Problem& p, slong prec) {
  Ball k;
  arb_set_d(k.get(), p.tf);
  arb_mul(k.get(), k.get(), k.get(), prec);
  Ball phi(p.phi), c(p.c);
  arb_mul(k.get(), k.get(), phi.get(), prec);
  arb_div(k.get(), k.get(), c.get(), prec);
  arb_mul(k.get(), k.get(), k.get(), prec);
  return k;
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

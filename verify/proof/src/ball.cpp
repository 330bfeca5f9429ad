#include "ball.hpp"

namespace arcverify::detail {

Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), ball_precision);
  return r;
}

Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.get(), a.get(), b.get(), ball_precision);
  return r;
}

Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  arb_mul(r.get(), a.get(), b.get(), ball_precision);
  return r;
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

bool certainly_ge(const Ball& a, const Ball& b) {
  return arb_ge(a.get(), b.get()) != 0;
}

bool certainly_gt(const Ball& a, const Ball& b) {
  return arb_gt(a.get(), b.get()) != 0;
}

}  // namespace arcverify::detail

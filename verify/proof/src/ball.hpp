#pragma once
// Internal to proof/: an Arb ball with a C++ lifetime, and the few operations the proofs use.
#include <arb.h>

#include "arcverify/solver/problem.hpp"

namespace arcverify::detail {

inline constexpr slong ball_precision = 64;  // bits: the margins proved are about 2^-43

class Ball {
 public:
  Ball() { arb_init(v_); }
  explicit Ball(double d) : Ball() { arb_set_d(v_, d); }
  ~Ball() { arb_clear(v_); }
  Ball(const Ball& other) : Ball() { arb_set(v_, other.v_); }
  Ball& operator=(const Ball& other) {
    arb_set(v_, other.v_);
    return *this;
  }
  arb_ptr get() { return v_; }
  arb_srcptr get() const { return v_; }

 private:
  arb_t v_;
};

Ball operator+(const Ball& a, const Ball& b);
Ball operator-(const Ball& a, const Ball& b);
Ball operator*(const Ball& a, const Ball& b);
Ball operator*(const Ball& a, long k);
Ball operator/(const Ball& a, long k);
Ball power(const Ball& base, unsigned long exponent);
// The ball holding every point of [lo, hi].
Ball interval(double lo, double hi);
// Certainly a <= b (every point of a below every point of b).
bool certainly_le(const Ball& a, const Ball& b);
// Certainly a > b (every point of a above every point of b).
bool certainly_gt(const Ball& a, const Ball& b);

// a b, a + b, a^2 and |a| at a chosen precision (the operators above use ball_precision).
Ball mul(const Ball& a, const Ball& b, slong prec);
Ball add(const Ball& a, const Ball& b, slong prec);
Ball sq(const Ball& a, slong prec);
Ball absolute(const Ball& a);

// kappa^2 = (phi t_f^2 / c)^2 from the problem's doubles, as a ball.
Ball kappa_squared(const Problem& p, slong prec);

// The ball's upper (lower) end as a double, rounded outward; +inf (-inf) for a ball without one.
double upper_double(const Ball& x);
double lower_double(const Ball& x);

}  // namespace arcverify::detail

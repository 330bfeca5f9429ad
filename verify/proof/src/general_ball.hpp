#pragma once
// Internal to proof/: what both ends of the general family's bracket proof share
// (bracket_proof.hpp).
#include <arb.h>

#include <vector>

#include "arcverify/solver/problem.hpp"
#include "ball.hpp"

namespace arcverify::detail {

// kappa^2 = (phi t_f^2 / c)^2 from the problem's doubles, exactly as a ball.
Ball general_kappa_squared(const Problem& p, slong prec);

// The coefficient of tau^j in the shifted Legendre polynomial L_k(2 tau - 1), an integer:
// (-1)^(k+j) C(k, j) C(k+j, j), exact in a double for k <= 21 (degree 24).
double shifted_legendre_coefficient(int k, int j);

// The ball's upper (lower) end as a double, rounded outward; +inf (-inf) for a ball without one.
double upper_double(const Ball& x);
double lower_double(const Ball& x);

// A ball's value set to x and y's relation, with the given precision (the operators of ball.hpp
// use ball_precision).
inline Ball mul(const Ball& a, const Ball& b, slong prec) {
  Ball r;
  arb_mul(r.get(), a.get(), b.get(), prec);
  return r;
}
inline Ball add(const Ball& a, const Ball& b, slong prec) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), prec);
  return r;
}

}  // namespace arcverify::detail

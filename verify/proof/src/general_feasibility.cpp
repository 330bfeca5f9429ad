// The lower end of the general family's bracket proved feasible (bracket_proof.hpp).
#include <fmt/format.h>

#include <vector>

#include "arcverify/proof/bracket_proof.hpp"
#include "arcverify/solver/general_poly.hpp"
#include "ball.hpp"

namespace arcverify {
namespace {

using detail::Ball;

// A piece this narrow that is not yet proved is not provable in this precision (or not true);
// so many pieces mean something is wrong.
constexpr double narrowest_piece = 1e-13;
constexpr long long piece_budget = 20000;
// Newton moves of a piece's centre onto the local maximum of h inside it.
constexpr int newton_moves = 4;

// The coefficient of tau^j in the shifted Legendre polynomial L_k(2 tau - 1), an integer:
// (-1)^(k+j) C(k, j) C(k+j, j), exact in a double for k <= 21 (degree 24).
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

// Q = tau (1 - tau) r in monomials of tau, as balls: r from the Legendre coefficients through
// the shifted Legendre polynomials' integer coefficients, the factor multiplied exactly.
std::vector<Ball> q_monomials(const Eigen::VectorXd& c, slong prec) {
  const auto n = static_cast<int>(c.size());
  std::vector<Ball> r(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j <= k; ++j) {
      Ball term(shifted_legendre_coefficient(k, j));
      Ball ck(c(k));
      arb_mul(term.get(), term.get(), ck.get(), prec);
      arb_add(r[j].get(), r[j].get(), term.get(), prec);
    }
  }
  std::vector<Ball> q(static_cast<std::size_t>(n + 2));  // degree n + 1 = m - 1
  for (int j = 0; j < n; ++j) {
    arb_add(q[j + 1].get(), q[j + 1].get(), r[j].get(), prec);
    arb_sub(q[j + 2].get(), q[j + 2].get(), r[j].get(), prec);
  }
  return q;
}

// Q's Taylor coefficients at tau0 (Horner's synthetic division, in balls), padded with zeros to
// length at least 4 so that P's first three exist.
std::vector<Ball> taylor_at(const std::vector<Ball>& q, double tau0, slong prec) {
  std::vector<Ball> t = q;
  const Ball x(tau0);
  const auto d = static_cast<int>(t.size()) - 1;
  for (int i = 0; i < d; ++i) {
    for (int j = d - 1; j >= i; --j) arb_addmul(t[j].get(), t[j + 1].get(), x.get(), prec);
  }
  while (t.size() < 4) t.emplace_back(0.0);
  return t;
}

// sum_{k >= from} |v_k| rho^(k - from), by Horner.
Ball abs_tail(const std::vector<Ball>& v, std::size_t from, const Ball& rho, slong prec) {
  Ball sum(0.0), a;
  for (std::size_t k = v.size(); k-- > from;) {
    arb_mul(sum.get(), sum.get(), rho.get(), prec);
    arb_abs(a.get(), v[k].get());
    arb_add(sum.get(), sum.get(), a.get(), prec);
  }
  return sum;
}

// h(tau0 + t) = a0 + a1 t + a2 t^2 + sum_{k >= 3} a_k t^k, and a bound of the sum over t^2
// for |t| <= rho: the coefficients of Phat^2 + Qhat^4 (Phat = sum |p_k| rho^k), which majorize
// |a_k|, beyond the second, written so that nothing cancels.
struct Expansion {
  Ball a0, a1, a2, tail;
};

Ball cubic_and_higher(const std::vector<Ball>& p, const std::vector<Ball>& q, const Ball& rho,
                      slong prec) {
  using detail::absolute;
  const Ball p0 = absolute(p[0]), p1 = absolute(p[1]), q0 = absolute(q[0]), q1 = absolute(q[1]);
  const Ball p2 = abs_tail(p, 2, rho, prec), p3 = abs_tail(p, 3, rho, prec);
  const Ball q2 = abs_tail(q, 2, rho, prec), q3 = abs_tail(q, 3, rho, prec);
  Ball two(2.0), t;
  // P^2: rho (2 p0 P3 + 2 p1 P2 + rho P2^2).
  Ball tail_p = add(mul(p0, p3, prec), mul(p1, p2, prec), prec);
  tail_p = add(mul(tail_p, two, prec), mul(rho, sq(p2, prec), prec), prec);
  // Q^4 = S^2, S = Qhat^2 = s0 + s1 rho + rho^2 S2, S2 = s2 + rho S3.
  const Ball s0 = sq(q0, prec), s1 = mul(two, mul(q0, q1, prec), prec);
  const Ball s2_tail = add(
      add(sq(q1, prec), mul(two, mul(q0, q2, prec), prec), prec),
      mul(rho, add(mul(two, mul(q1, q2, prec), prec), mul(rho, sq(q2, prec), prec), prec), prec),
      prec);
  const Ball s3_tail = add(mul(two, add(mul(q0, q3, prec), mul(q1, q2, prec), prec), prec),
                           mul(rho, sq(q2, prec), prec), prec);
  Ball tail_q = add(mul(s0, s3_tail, prec), mul(s1, s2_tail, prec), prec);
  tail_q = add(mul(tail_q, two, prec), mul(rho, sq(s2_tail, prec), prec), prec);
  t = add(tail_p, tail_q, prec);
  return mul(t, rho, prec);
}

Expansion expand(const std::vector<Ball>& qt, const Ball& rho, slong prec) {
  std::vector<Ball> p(qt.size() - 1);
  for (std::size_t k = 0; k + 1 < qt.size(); ++k) {
    arb_mul_si(p[k].get(), qt[k + 1].get(), static_cast<slong>(k + 1), prec);
  }
  const Ball &q0 = qt[0], &q1 = qt[1], &q2 = qt[2];
  const Ball q0sq = sq(q0, prec), q0cube = mul(q0sq, q0, prec);
  Expansion e;
  e.a0 = add(sq(p[0], prec), sq(q0sq, prec), prec);
  Ball two(2.0), four(4.0), six(6.0);
  e.a1 = add(mul(two, mul(p[0], p[1], prec), prec), mul(four, mul(q0cube, q1, prec), prec), prec);
  e.a2 = add(add(sq(p[1], prec), mul(two, mul(p[0], p[2], prec), prec), prec),
             add(mul(six, mul(q0sq, sq(q1, prec), prec), prec),
                 mul(four, mul(q0cube, q2, prec), prec), prec),
             prec);
  e.tail = cubic_and_higher(p, qt, rho, prec);
  return e;
}

// a0 + a1 t + A t^2 <= kappa^2 for every t in [lo, hi], A an upper bound of a2 + tail: at both
// ends, and at the vertex where the quadratic is concave and the vertex may lie inside. Each
// candidate is compared on its own (a union of balls would round its upper end outward, so an
// end touching kappa^2 exactly would never prove).
bool quadratic_below(const Expansion& e, const Ball& lo, const Ball& hi, const Ball& k2,
                     slong prec) {
  Ball a = add(e.a2, e.tail, prec);
  arf_t up;
  arf_init(up);
  arb_get_ubound_arf(up, a.get(), prec);
  arb_set_arf(a.get(), up);
  arf_clear(up);
  auto at = [&](const Ball& t) {
    return add(e.a0, mul(t, add(e.a1, mul(a, t, prec), prec), prec), prec);
  };
  if (!arb_le(at(lo).get(), k2.get()) || !arb_le(at(hi).get(), k2.get())) return false;
  if (!arb_is_negative(a.get())) return true;  // convex: its maximum is at an end
  // The vertex -a1 / (2A), where the concave quadratic is a0 + a1^2 / (-4A).
  Ball vertex, top, minus_four_a = mul(Ball(-4.0), a, prec);
  arb_div(vertex.get(), e.a1.get(), minus_four_a.get(), prec);
  arb_mul_2exp_si(vertex.get(), vertex.get(), 1);  // -a1 / (2A) = 2 a1 / (-4A)
  if (arb_lt(vertex.get(), lo.get()) || arb_gt(vertex.get(), hi.get())) return true;
  arb_div(top.get(), sq(e.a1, prec).get(), minus_four_a.get(), prec);
  arb_add(top.get(), top.get(), e.a0.get(), prec);
  return arb_le(top.get(), k2.get()) != 0;
}

struct Piece {
  double a, b;
};

// One piece: proved below kappa^2 (true), or not (false; infeasible says it is proved above).
struct Verdict {
  bool below = false, above = false;
  double at = 0.0;
};

Verdict enclose(const std::vector<Ball>& q, const Piece& piece, const Ball& k2, slong prec) {
  // A piece at an end of [0, 1] is expanded at that end, where h may touch kappa^2 with h' != 0
  // (the at-rest ends: Q = 0 there, h = P^2): the majorant's linear term then proves it whole.
  double centre = piece.a == 0.0 ? 0.0 : piece.b == 1.0 ? 1.0 : piece.a + (piece.b - piece.a) / 2;
  Verdict v;
  for (int move = 0; move <= newton_moves; ++move) {
    Ball lo(piece.a), hi(piece.b), c(centre), rho;
    arb_sub(lo.get(), lo.get(), c.get(), prec);
    arb_sub(hi.get(), hi.get(), c.get(), prec);
    Ball abs_lo, abs_hi;
    arb_abs(abs_lo.get(), lo.get());
    arb_abs(abs_hi.get(), hi.get());
    arf_t r;
    arf_init(r);
    arb_get_ubound_arf(r, abs_lo.get(), prec);
    arf_t r2;
    arf_init(r2);
    arb_get_ubound_arf(r2, abs_hi.get(), prec);
    arf_max(r, r, r2);
    arb_set_arf(rho.get(), r);
    arf_clear(r);
    arf_clear(r2);
    const Expansion e = expand(taylor_at(q, centre, prec), rho, prec);
    v.at = centre;
    if (arb_gt(e.a0.get(), k2.get())) {
      v.above = true;
      return v;
    }
    if (quadratic_below(e, lo, hi, k2, prec)) {
      v.below = true;
      return v;
    }
    // Newton towards the local maximum, h'(centre + t) = a1 + 2 a2 t = 0, only where the
    // quadratic majorant is concave over the piece (else the piece is too wide: bisected).
    Ball majorant = add(e.a2, e.tail, prec);
    if (!arb_is_negative(majorant.get())) return v;
    const double step = -arf_get_d(arb_midref(e.a1.get()), ARF_RND_NEAR) /
                        (2 * arf_get_d(arb_midref(e.a2.get()), ARF_RND_NEAR));
    const double next = centre + step;
    if (!(next > piece.a && next < piece.b) || next == centre) return v;
    centre = next;
  }
  return v;
}

// What one precision decided: proved, proved infeasible (final), or neither (more may tell).
enum class Decided { feasible, infeasible, undecided };

// Every piece of [0, 1] below kappa^2, bisecting the pieces not yet proved; the reason in
// out.failure where not.
Decided prove_on_unit_interval(const std::vector<Ball>& q, const Ball& k2, slong prec,
                               LowerEndProof& out) {
  // Uniform pieces of width about 1 / deg Q to start: wider ones are never proved.
  const auto start = static_cast<int>(q.size());
  // The ends first: where h is above kappa^2 there, say so (bisection would only narrow onto it).
  for (const double end : {0.0, 1.0}) {
    const Expansion e = expand(taylor_at(q, end, prec), Ball(0.0), prec);
    if (arb_gt(e.a0.get(), k2.get())) {
      out.failure = fmt::format("lower end: infeasible at tau = {}", end);
      return Decided::infeasible;
    }
  }
  std::vector<Piece> pieces;
  for (int i = start; i-- > 0;) {
    pieces.push_back({static_cast<double>(i) / start, i + 1 == start ? 1.0 : (i + 1.0) / start});
  }
  while (!pieces.empty()) {
    const Piece piece = pieces.back();
    pieces.pop_back();
    if (++out.pieces > piece_budget) {
      out.failure = fmt::format("lower end: more than {} tau pieces", piece_budget);
      return Decided::undecided;
    }
    const Verdict v = enclose(q, piece, k2, prec);
    if (v.below) continue;
    if (v.above) {
      out.failure = fmt::format("lower end: infeasible at tau = {:.17g}", v.at);
      return Decided::infeasible;
    }
    const double mid = piece.a + (piece.b - piece.a) / 2;
    if (piece.b - piece.a < narrowest_piece || mid <= piece.a || mid >= piece.b) {
      out.failure = fmt::format("lower end: not separated from the limit at tau = {:.17g}", mid);
      return Decided::undecided;
    }
    pieces.push_back({piece.a, mid});
    pieces.push_back({mid, piece.b});
  }
  return Decided::feasible;
}

}  // namespace

LowerEndProof prove_general_feasible(const Problem& problem, int degree, const Eigen::VectorXd& c) {
  LowerEndProof out;
  if (degree < limits::general_degree_min || degree > limits::general_degree_max ||
      c.size() != degree - 2 || !c.allFinite()) {
    out.failure = fmt::format("lower end: {} coefficients for degree {}", c.size(), degree);
    return out;
  }
  // 64 bits first; 192 where cancellation leaves 64 undecided (a proved infeasibility is final).
  for (const slong prec : {64, 192}) {
    out.failure.clear();
    out.pieces = 0;  // each precision has the whole piece budget
    const Ball k2 = detail::kappa_squared(problem, prec);
    const Decided d = prove_on_unit_interval(q_monomials(c, prec), k2, prec, out);
    out.feasible = d == Decided::feasible;
    if (d != Decided::undecided) break;
  }
  if (!out.feasible) return out;
  // s / c = c_0 / 6 - c_2 / 30 (general_poly.hpp), times c, rounded down.
  Ball s(c(0)), radius(problem.c);
  arb_div_si(s.get(), s.get(), 6, 128);
  if (c.size() > 2) {
    Ball c2(c(2));
    arb_div_si(c2.get(), c2.get(), 30, 128);
    arb_sub(s.get(), s.get(), c2.get(), 128);
  }
  arb_mul(s.get(), s.get(), radius.get(), 128);
  out.distance = detail::lower_double(s);
  return out;
}

}  // namespace arcverify

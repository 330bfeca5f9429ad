// The upper end of the general family's bracket: weak duality evaluated in balls, the quadratic
// part of the Lagrangian proved positive definite by a Cholesky factorization in balls
// (bracket_proof.hpp).
#include <arb_mat.h>
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "arcverify/proof/bracket_proof.hpp"
#include "arcverify/solver/general_poly.hpp"
#include "ball.hpp"

namespace arcverify {
namespace {

using detail::Ball;

class Matrix {
 public:
  Matrix(slong rows, slong cols) { arb_mat_init(m_, rows, cols); }
  ~Matrix() { arb_mat_clear(m_); }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
  arb_ptr at(slong i, slong j) { return arb_mat_entry(m_, i, j); }
  arb_mat_struct* get() { return m_; }

 private:
  arb_mat_t m_;
};

// q_k = tau (1 - tau) L_k(2 tau - 1) and p_k = q_k' at one node, in balls: the recurrence of
// GeneralBasis::rows, with tau exact.
void rows_at(double tau, slong prec, std::vector<Ball>& q, std::vector<Ball>& p) {
  const auto n = static_cast<slong>(q.size());
  Ball x(tau), w(tau), dw(tau), one(1.0);
  arb_mul_2exp_si(x.get(), x.get(), 1);
  arb_sub(x.get(), x.get(), one.get(), prec);  // 2 tau - 1
  Ball rest;
  arb_sub(rest.get(), one.get(), w.get(), prec);
  arb_mul(w.get(), w.get(), rest.get(), prec);  // tau (1 - tau)
  arb_neg(dw.get(), x.get());                   // 1 - 2 tau
  Ball l_prev(0.0), l(1.0), d_prev(0.0), dl(0.0), t;
  for (slong k = 0; k < n; ++k) {
    arb_mul(q[k].get(), w.get(), l.get(), prec);
    arb_mul(p[k].get(), dw.get(), l.get(), prec);
    arb_mul(t.get(), w.get(), dl.get(), prec);
    arb_mul_2exp_si(t.get(), t.get(), 1);
    arb_add(p[k].get(), p[k].get(), t.get(), prec);
    // (k + 1) L_{k+1} = (2k + 1) x L_k - k L_{k-1}; L'_{k+1} = L'_{k-1} + (2k + 1) L_k.
    Ball l_next, d_next;
    arb_mul(l_next.get(), x.get(), l.get(), prec);
    arb_mul_si(l_next.get(), l_next.get(), 2 * k + 1, prec);
    arb_submul_si(l_next.get(), l_prev.get(), k, prec);
    arb_div_si(l_next.get(), l_next.get(), k + 1, prec);
    arb_mul_si(d_next.get(), l.get(), 2 * k + 1, prec);
    arb_add(d_next.get(), d_next.get(), d_prev.get(), prec);
    l_prev = l, l = l_next;
    d_prev = dl, dl = d_next;
  }
}

Ball dot(const std::vector<Ball>& row, const std::vector<Ball>& y, slong prec) {
  Ball s(0.0);
  for (std::size_t k = 0; k < row.size(); ++k) arb_addmul(s.get(), row[k].get(), y[k].get(), prec);
  return s;
}

// The Lagrangian of the scaled problem at y, its gradient and the quadratic part's matrix H0.
struct Expanded {
  Ball value;
  std::vector<Ball> gradient;
};

Expanded lagrangian(const DualWitness& wit, const Ball& a, const Ball& b, Matrix& h0, slong prec) {
  const auto n = static_cast<std::size_t>(wit.y.size());
  std::vector<Ball> y(n), q(n), p(n);
  for (std::size_t k = 0; k < n; ++k) arb_set_d(y[k].get(), wit.y(static_cast<Eigen::Index>(k)));
  Expanded e{Ball(0.0), std::vector<Ball>(n)};
  // -6 w.y = -y_0 + y_2 / 5, its gradient (-1, 0, 1/5, 0, ...).
  arb_neg(e.value.get(), y[0].get());
  arb_set_si(e.gradient[0].get(), -1);
  if (n > 2) {
    Ball fifth(1.0);
    arb_div_si(fifth.get(), fifth.get(), 5, prec);
    e.gradient[2] = fifth;
    arb_addmul(e.value.get(), y[2].get(), fifth.get(), prec);
  }
  for (std::size_t j = 0; j < wit.nodes.size(); ++j) {
    rows_at(wit.nodes[j], prec, q, p);
    const Ball mu(wit.mu(static_cast<Eigen::Index>(j)));
    const Ball pv = dot(p, y, prec), qv = dot(q, y, prec);
    const Ball qv3 = detail::mul(detail::mul(qv, qv, prec), qv, prec);
    // mu (a pv^2 + b qv^4 - 1), and its gradient mu (2 a pv p + 4 b qv^3 q).
    Ball g = detail::add(detail::mul(a, detail::mul(pv, pv, prec), prec),
                         detail::mul(b, detail::mul(qv3, qv, prec), prec), prec);
    arb_sub_si(g.get(), g.get(), 1, prec);
    arb_addmul(e.value.get(), mu.get(), g.get(), prec);
    Ball gp = detail::mul(mu, detail::mul(a, pv, prec), prec), gq;
    arb_mul_2exp_si(gp.get(), gp.get(), 1);
    gq = detail::mul(mu, detail::mul(b, qv3, prec), prec);
    arb_mul_2exp_si(gq.get(), gq.get(), 2);
    Ball two_mu_a = detail::mul(mu, a, prec), weight;
    arb_mul_2exp_si(two_mu_a.get(), two_mu_a.get(), 1);
    for (std::size_t k = 0; k < n; ++k) {
      arb_addmul(e.gradient[k].get(), gp.get(), p[k].get(), prec);
      arb_addmul(e.gradient[k].get(), gq.get(), q[k].get(), prec);
      // H0 += 2 a mu p p^T, its lower triangle.
      arb_mul(weight.get(), two_mu_a.get(), p[k].get(), prec);
      for (std::size_t l = 0; l <= k; ++l) {
        arb_addmul(h0.at(static_cast<slong>(k), static_cast<slong>(l)), weight.get(), p[l].get(),
                   prec);
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t l = 0; l < k; ++l) {
      arb_set(h0.at(static_cast<slong>(l), static_cast<slong>(k)),
              h0.at(static_cast<slong>(k), static_cast<slong>(l)));
    }
  }
  return e;
}

std::string check_witness(int degree, const DualWitness& w) {
  if (degree < limits::general_degree_min || degree > limits::general_degree_max ||
      w.y.size() != degree - 2 || !w.y.allFinite()) {
    return fmt::format("upper end: {} variables for degree {}", w.y.size(), degree);
  }
  if (w.mu.size() != static_cast<Eigen::Index>(w.nodes.size()) || w.nodes.empty()) {
    return fmt::format("upper end: {} multipliers for {} nodes", w.mu.size(), w.nodes.size());
  }
  for (std::size_t j = 0; j < w.nodes.size(); ++j) {
    const double mu = w.mu(static_cast<Eigen::Index>(j));
    if (!(w.nodes[j] >= 0.0 && w.nodes[j] <= 1.0) || !(mu >= 0.0) || !std::isfinite(mu)) {
      return fmt::format("upper end: node {} at tau = {} with mu = {}", j, w.nodes[j], mu);
    }
  }
  if (!(w.scale > 0.0) || !std::isfinite(w.scale)) return "upper end: scale not positive";
  return "";
}

// The bound at one precision; false where H0 is not certainly positive definite.
bool bound_at(const Problem& problem, const DualWitness& wit, slong prec, Ball& s) {
  const auto n = static_cast<slong>(wit.y.size());
  const Ball k2 = detail::kappa_squared(problem, prec);
  Ball u(wit.scale), a, b;
  arb_mul(a.get(), u.get(), u.get(), prec);
  arb_mul(b.get(), a.get(), a.get(), prec);
  arb_div(a.get(), a.get(), k2.get(), prec);  // (U / kappa)^2
  arb_div(b.get(), b.get(), k2.get(), prec);  // U^4 / kappa^2
  Matrix h0(n, n), g(n, 1), x(n, 1);
  const Expanded e = lagrangian(wit, a, b, h0, prec);
  for (slong k = 0; k < n; ++k) arb_set(g.at(k, 0), e.gradient[static_cast<std::size_t>(k)].get());
  if (arb_mat_spd_solve(x.get(), h0.get(), g.get(), prec) == 0) return false;
  // s / c <= U (-L + g^T H0^-1 g / 2) / 6, times c.
  Ball quadratic(0.0);
  for (slong k = 0; k < n; ++k) arb_addmul(quadratic.get(), g.at(k, 0), x.at(k, 0), prec);
  arb_mul_2exp_si(quadratic.get(), quadratic.get(), -1);
  arb_sub(s.get(), quadratic.get(), e.value.get(), prec);
  arb_mul(s.get(), s.get(), u.get(), prec);
  arb_div_si(s.get(), s.get(), 6, prec);
  const Ball radius(problem.c);
  arb_mul(s.get(), s.get(), radius.get(), prec);
  return true;
}

}  // namespace

UpperEndProof prove_dual_bound(const Problem& problem, int degree, const DualWitness& witness) {
  UpperEndProof out;
  out.failure = check_witness(degree, witness);
  if (!out.failure.empty()) return out;
  // 64 bits suffice unless H0 is ill-conditioned (mu spans many decades); then more.
  for (const slong prec : {64, 128, 256}) {
    Ball s;
    if (!bound_at(problem, witness, prec, s)) continue;
    out.distance = detail::upper_double(s);
    out.proved = std::isfinite(out.distance);
    if (out.proved) return out;
  }
  out.failure = "upper end: the Lagrangian's quadratic part is not certainly positive definite";
  return out;
}

}  // namespace arcverify

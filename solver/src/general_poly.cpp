#include "arcverify/solver/general_poly.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <boost/math/special_functions/binomial.hpp>

#include "arcverify/solver/problem.hpp"

namespace arcverify {
namespace {

double binomial(int n, int k) {
  return boost::math::binomial_coefficient<double>(static_cast<unsigned>(n),
                                                   static_cast<unsigned>(k));
}

// Bernstein coefficients of degree d of the shifted Legendre polynomial L_k(2 tau - 1), k <= d:
// (-1)^(k+i) C(k, i) at degree k, then elevated to degree d (convex combinations).
Eigen::VectorXd legendre_in_bernstein(int k, int d) {
  Eigen::VectorXd b(d + 1);
  for (int j = 0; j <= d; ++j) {
    double sum = 0.0;
    for (int i = std::max(0, j - (d - k)); i <= std::min(k, j); ++i) {
      const double sign = (k + i) % 2 == 0 ? 1.0 : -1.0;
      sum += sign * binomial(k, i) * binomial(k, i) * binomial(d - k, j - i);
    }
    b(j) = sum / binomial(d, j);
  }
  return b;
}

// The worst-case relative rounding of a dot product of length n (Higham's gamma_n), padded
// for the few operations each matrix entry took.
double gamma(int n) {
  const double u = std::numeric_limits<double>::epsilon() / 2;
  return (n + 16) * u / (1.0 - (n + 16) * u);
}

}  // namespace

GeneralBasis::GeneralBasis(int degree) : m_(degree) {
  if (degree < limits::general_degree_min || degree > limits::general_degree_max) {
    throw InvalidInput("general polynomial degree " + std::to_string(degree) + ": must be in [" +
                       std::to_string(limits::general_degree_min) + ", " +
                       std::to_string(limits::general_degree_max) + "]");
  }
  const int n = size();
  weights_ = Eigen::VectorXd::Zero(n);
  // int_0^1 tau (1 - tau) L_k = (1/8) int_-1^1 (1 - x^2) P_k(x) dx, 1 - x^2 = (2/3)(P_0 - P_2).
  weights_(0) = 1.0 / 6.0;
  if (n > 2) weights_(2) = -1.0 / 30.0;
  const int d = m_ - 3;                     // degree of r
  to_q_ = Eigen::MatrixXd::Zero(d + 3, n);  // Q has degree m - 1
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd r = legendre_in_bernstein(k, d);
    // tau (1 - tau) B_i^d = C(d, i) / C(d + 2, i + 1) B_{i+1}^{d+2}.
    for (int i = 0; i <= d; ++i) to_q_(i + 1, k) = r(i) * binomial(d, i) / binomial(d + 2, i + 1);
  }
  // The derivative of a Bernstein form of degree m - 1: (m - 1)(q_{i+1} - q_i), degree m - 2.
  to_p_ = Eigen::MatrixXd(d + 2, n);
  for (int i = 0; i <= d + 1; ++i) to_p_.row(i) = (m_ - 1.0) * (to_q_.row(i + 1) - to_q_.row(i));
  abs_q_ = to_q_.cwiseAbs();
  abs_p_ = to_p_.cwiseAbs();
}

void GeneralBasis::rows(double tau, Eigen::Ref<Eigen::VectorXd> q,
                        Eigen::Ref<Eigen::VectorXd> p) const {
  const double x = 2.0 * tau - 1.0;
  const double w = tau * (1.0 - tau), dw = 1.0 - 2.0 * tau;
  double l_prev = 0.0, l = 1.0;   // L_{k-1}, L_k at x
  double d_prev = 0.0, dl = 0.0;  // their derivatives in x
  for (int k = 0; k < size(); ++k) {
    q(k) = w * l;
    p(k) = dw * l + w * 2.0 * dl;  // d/dtau = 2 d/dx
    // (k + 1) L_{k+1} = (2k + 1) x L_k - k L_{k-1}; L'_{k+1} = L'_{k-1} + (2k + 1) L_k.
    const double l_next = ((2.0 * k + 1.0) * x * l - k * l_prev) / (k + 1.0);
    const double d_next = d_prev + (2.0 * k + 1.0) * l;
    l_prev = l, l = l_next;
    d_prev = dl, dl = d_next;
  }
}

double GeneralBasis::q_at(const Eigen::VectorXd& c, double tau) const {
  Eigen::VectorXd q(size()), p(size());
  rows(tau, q, p);
  return q.dot(c);
}

double GeneralBasis::p_at(const Eigen::VectorXd& c, double tau) const {
  Eigen::VectorXd q(size()), p(size());
  rows(tau, q, p);
  return p.dot(c);
}

BernsteinForm GeneralBasis::bernstein(const Eigen::VectorXd& c) const {
  const Eigen::VectorXd abs_c = c.cwiseAbs();
  BernsteinForm b{to_q_ * c, to_p_ * c, 0.0, 0.0};
  b.q_error = gamma(2 * m_) * (abs_q_ * abs_c).maxCoeff();
  b.p_error = gamma(2 * m_) * (abs_p_ * abs_c).maxCoeff();
  return b;
}

Eigen::VectorXd GeneralBasis::physical_coefficients(const Eigen::VectorXd& c, double tf) const {
  // r in monomials by the recurrence, then Q = (tau - tau^2) r, theta = int Q.
  const int n = size();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(n), cur = Eigen::VectorXd::Zero(n);
  cur(0) = 1.0;  // L_0 in monomials of tau
  for (int k = 0; k < n; ++k) {
    r += c(k) * cur;
    if (k + 1 == n) break;
    // L_{k+1} = ((2k + 1)(2 tau - 1) L_k - k L_{k-1}) / (k + 1).
    Eigen::VectorXd next = -(2.0 * k + 1.0) * cur - k * prev;
    next.tail(n - 1) += 2.0 * (2.0 * k + 1.0) * cur.head(n - 1);
    next /= k + 1.0;
    prev = cur, cur = next;
  }
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m_ - 1);  // lambda_2 .. lambda_m
  for (int j = 0; j < n; ++j) {
    // tau^(j+1) r_j contributes r_j tau^(j+2) / (j + 2) to theta; -tau^(j+2) r_j: tau^(j+3).
    lambda(j) += r(j) / (j + 2.0);
    lambda(j + 1) -= r(j) / (j + 3.0);
  }
  for (int k = 2; k <= m_; ++k) lambda(k - 2) /= std::pow(tf, k);
  return lambda;
}

}  // namespace arcverify

#pragma once
// The general polynomial family of degree m (docs/design.md §2.9): theta of degree m, in normalized
// time tau = t / t_f:
//   Q(tau) = theta' t_f = tau (1 - tau) r(tau),  r = sum_{k=0}^{m-3} c_k L_k(2 tau - 1),
// with L_k the Legendre polynomials (shifted Legendre in tau: monomials are hopeless past
// m ~ 10). P = Q' = theta'' t_f^2. At rest at both ends by construction (Q(0) = Q(1) = 0),
// theta(0) = 0; s/c = theta(t_f) = int_0^1 Q = c_0 / 6 - c_2 / 30, and |a| <= Phi is
// h = P^2 + Q^4 <= kappa^2. The two-term family of degree n is the case r = A + B tau^(n-3).
#include <Eigen/Dense>

namespace arcverify {

namespace limits {
inline constexpr int general_degree_min = 3;
inline constexpr int general_degree_max = 24;
}  // namespace limits

// Bernstein coefficients on [0, 1] of Q (degree m - 1) and P (degree m - 2), each with a bound on
// its rounding (every coefficient is within `error` of the exact one).
struct BernsteinForm {
  Eigen::VectorXd q, p;
  double q_error = 0.0, p_error = 0.0;
};

class GeneralBasis {
 public:
  // InvalidInput for a degree outside [general_degree_min, general_degree_max].
  explicit GeneralBasis(int degree);

  int degree() const { return m_; }
  int size() const { return m_ - 2; }  // coefficients c_0 .. c_{m-3}

  // Q and P of each basis function at tau, in one pass of the Legendre recurrence.
  void rows(double tau, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> p) const;
  double q_at(const Eigen::VectorXd& c, double tau) const;
  double p_at(const Eigen::VectorXd& c, double tau) const;

  // s/c of a coefficient vector, and its gradient (constant: the objective is linear).
  double distance(const Eigen::VectorXd& c) const { return weights_.dot(c); }
  const Eigen::VectorXd& distance_weights() const { return weights_; }

  BernsteinForm bernstein(const Eigen::VectorXd& c) const;

  // theta(t) = sum_{k=2}^{m} lambda_k t^k [rad/s^k], element k - 2. Through the monomial
  // basis, so ill-conditioned past m ~ 10: for display, never for a verdict.
  Eigen::VectorXd physical_coefficients(const Eigen::VectorXd& c, double tf) const;

 private:
  int m_;
  Eigen::VectorXd weights_;
  Eigen::MatrixXd to_q_, to_p_;  // coefficients -> Bernstein coefficients of Q, P
  Eigen::MatrixXd abs_q_, abs_p_;
};

}  // namespace arcverify

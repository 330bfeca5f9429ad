#pragma once
// The discretized max-distance problem shared by every optimizer (docs/design.md §2.6), so that
// Ipopt and NLopt solve exactly the same thing.
//
// Variables y = (theta1, theta2) / U, with U an a-priori upper bound on theta2* (the smallest
// single-point bound over a few tau uniform in tau^(n-1): valid whichever points bind, and within
// a few percent of the optimum for every n and kappa, so y is O(1) and the start is feasible).
//   minimize    f(y) = -n (y1 + y2)                      (= -s(t_f) n / (c U))
//   subject to  e(y) = n y1 + (n-1) y2 = 0               (v(t_f) = 0, eq. 6a)
//               c_j(y) = (P_j^2 + Q_j^4) / kappa^2 - 1 <= 0 at every node tau_j
// with P_j = U (alpha_j y1 + beta_j y2) = theta'' t_f^2 and Q_j = U (gamma_j y1 + delta_j y2) =
// theta' t_f. The one-variable form eliminates y1 = -(n-1)/n y2 through e(y) = 0.
#include <array>
#include <vector>

#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/trajectory.hpp"

namespace arcverify {

class Formulation {
 public:
  Formulation(const Problem& problem, int uniform_nodes, int scale_samples);

  int degree() const { return n_; }
  double kappa() const { return kappa_; }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  bool has_node(double tau) const;
  void add_node(double tau);

  // Two-variable form.
  double objective(const double* y) const { return -(y[0] + y[1]); }
  std::array<double, 2> objective_gradient() const { return {-1.0, -1.0}; }
  double equality(const double* y) const { return n_ * y[0] + (n_ - 1.0) * y[1]; }
  std::array<double, 2> equality_gradient() const { return {1.0 * n_, n_ - 1.0}; }
  double inequality(int j, const double* y) const;
  std::array<double, 2> inequality_gradient(int j, const double* y) const;
  // Lower triangle (00, 10, 11) of the Hessian of c_j.
  std::array<double, 3> inequality_hessian(int j, const double* y) const;

  // One-variable form in y2 (y1 eliminated): f = -y2, c_j(y2) and its derivative.
  double inequality_1d(int j, double y2) const;
  double inequality_1d_derivative(int j, double y2) const;
  std::array<double, 2> expand_1d(double y2) const { return {-(n_ - 1.0) / n_ * y2, y2}; }

  ScaledCoefficients to_scaled(const double* y) const { return {scale_ * y[0], scale_ * y[1]}; }
  // At rest at the end, theta2 = fraction * U: feasible and interior for fraction < 1.
  std::array<double, 2> start(double fraction) const { return expand_1d(fraction); }

 private:
  struct Node {
    double tau, alpha, beta, gamma, delta;
  };
  Node make_node(double tau) const;

  int n_;
  double kappa_;
  double scale_;
  double a2_;  // (U / kappa)^2
  double b2_;  // (U^2 / kappa)^2
  std::vector<Node> nodes_;
};

// theta2 upper bound from `samples` tau with tau^(n-1) = i / samples, i = 1..samples [rad].
double a_priori_scale(const Problem& problem, int samples);

}  // namespace arcverify

#pragma once
// Internal: the general polynomial problem of docs/design.md §2.9 on a node set, shared by Ipopt
// and NLopt so that both solve exactly the same thing.
//
// Variables y with c = U y, U = min(kappa, sqrt(kappa)) (Q is O(kappa) for small kappa, where P
// binds, and O(sqrt(kappa)) for large, where Q^4 does), so y is O(1):
//   minimize    f(y) = -6 w.y                                  (= -6 (s/c) / U)
//   subject to  g_j(y) = (U p_j.y)^2 / kappa^2 + (U q_j.y)^4 / kappa^2 - 1 <= 0
// with q_j, p_j the basis rows of Q, P at node tau_j. Convex: one good start suffices.
#include <Eigen/Dense>
#include <vector>

#include "arcverify/proof/bracket_proof.hpp"
#include "arcverify/solver/general_poly.hpp"

namespace arcverify::detail {

class GeneralFormulation {
 public:
  GeneralFormulation(int degree, double kappa, int uniform_nodes);

  const GeneralBasis& basis() const { return basis_; }
  int size() const { return basis_.size(); }
  double kappa() const { return kappa_; }
  int node_count() const { return static_cast<int>(tau_.size()); }
  bool has_node(double tau) const;
  void add_node(double tau);

  double objective(const Eigen::VectorXd& y) const {
    return -6.0 * basis_.distance_weights().dot(y);
  }
  Eigen::VectorXd objective_gradient() const { return -6.0 * basis_.distance_weights(); }
  double constraint(int j, const Eigen::VectorXd& y) const;
  Eigen::VectorXd constraint_gradient(int j, const Eigen::VectorXd& y) const;
  // Adds weight times the Hessian of g_j to h (full, symmetric).
  void add_constraint_hessian(int j, const Eigen::VectorXd& y, double weight,
                              Eigen::MatrixXd& h) const;

  Eigen::VectorXd coefficients(const Eigen::VectorXd& y) const { return scale_ * y; }
  double distance(const Eigen::VectorXd& y) const { return scale_ * basis_.distance(y); }  // s/c
  // Feasible and interior: r = A, with A^2 + A^4 / 256 well inside kappa^2.
  Eigen::VectorXd start() const;

  // Where the proved dual bound (arcverify/proof/bracket_proof.hpp) is evaluated: the nodes with
  // a multiplier above 1e-9 of the largest, and every k-th node, m - 1 or more in all, with their
  // multipliers floored there (so that the Lagrangian's quadratic part sum mu_j 2 a p_j p_j^T is
  // positive definite: P vanishes at no m - 1 distinct nodes), and, from y, Newton's minimizer
  // of their Lagrangian L(y) = f(y) + sum mu_j g_j(y). Any witness gives a valid bound; this
  // one a tight one. Empty y where mu is unusable.
  DualWitness dual_witness(const Eigen::VectorXd& y, const Eigen::VectorXd& mu) const;
  // The same bound in floating point, for where the proof fails (then unproved): L at the
  // witness minus |grad|^2 / (2 sigma), sigma the smallest eigenvalue of the quadratic part,
  // with a rounding allowance. +inf where no bound results.
  double estimated_dual_bound(const DualWitness& witness) const;
  // Multipliers for a solver that returns none (SLSQP): least squares on the stationarity
  // condition over the nearly active nodes, negative entries clipped (any mu >= 0 is valid).
  Eigen::VectorXd estimate_multipliers(const Eigen::VectorXd& y) const;

 private:
  GeneralBasis basis_;
  double kappa_;
  double scale_;
  double a_, b_;  // (U / kappa)^2, U^4 / kappa^2
  std::vector<double> tau_;
  std::vector<Eigen::VectorXd> q_, p_;
};

}  // namespace arcverify::detail

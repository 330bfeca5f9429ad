#pragma once
// A proof, in ball arithmetic (Arb), of the general polynomial family's bracket on its best
// distance (docs/design.md §2.9, §2.5): s* is in [lower, upper] because
//   - lower: the polynomial with the given coefficients c (Legendre basis, taken exactly; Q =
//     tau (1 - tau) r, so at rest at both ends by construction) has P^2 + Q^4 <= kappa^2 on all
//     of [0, 1], proved piece by piece with a Taylor expansion of h = P^2 + Q^4 at a centre of
//     each piece (Newton-moved onto a local maximum where one is near) whose cubic and higher
//     terms are bounded into the quadratic one, so that a piece around a maximum is proved
//     whole; lower is its distance c * (c_0 / 6 - c_2 / 30), rounded down;
//   - upper: weak duality on the relaxation to finitely many nodes tau_j in [0, 1]. For mu >= 0
//     the Lagrangian L(y) = -6 w.y + sum mu_j (g_j(y)) of the scaled problem is the quadratic
//     part y^T H0 y / 2 (H0 = sum mu_j 2 (U / kappa)^2 p_j p_j^T) plus a convex rest, so
//     L(y + d) >= L(y) + grad L(y).d + d^T H0 d / 2 >= L(y) - grad^T H0^-1 grad / 2 for every
//     d once H0 is positive definite, proved by a Cholesky factorization in balls; then
//     s* <= c U (-L(y) + grad^T H0^-1 grad / 2) / 6, rounded up. No eigenvalue, no slack.
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct LowerEndProof {
  bool feasible = false;  // P^2 + Q^4 <= kappa^2 proved on all of [0, 1]
  double distance = 0.0;  // s = c (c_0 / 6 - c_2 / 30) [m], rounded down
  long long pieces = 0;   // tau pieces enclosed
  std::string failure;    // why not proved, empty when it was
};

// c: the coefficients c_0 .. c_(degree-3) of r in the shifted Legendre basis (general_poly.hpp),
// in normalized units (Q = theta' t_f).
LowerEndProof prove_general_feasible(const Problem& problem, int degree, const Eigen::VectorXd& c);

// What the dual bound is evaluated at: any nodes in [0, 1], any mu >= 0 and any y give a valid
// bound; the solver's give a tight one.
struct DualWitness {
  double scale = 1.0;         // U > 0: c = U y
  std::vector<double> nodes;  // tau_j in [0, 1]
  Eigen::VectorXd mu;         // one per node, >= 0
  Eigen::VectorXd y;          // the point the Lagrangian is expanded at
};

struct UpperEndProof {
  bool proved = false;
  double distance = std::numeric_limits<double>::infinity();  // s [m], rounded up
  std::string failure;
};

UpperEndProof prove_dual_bound(const Problem& problem, int degree, const DualWitness& witness);

}  // namespace arcverify

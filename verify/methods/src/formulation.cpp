#include "arcverify/methods/formulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arcverify/solver/certified.hpp"

namespace arcverify {

// Samples uniform in u = tau^(n-1), not in tau: the features that bind (the velocity peak at
// 1 - tau = 1/(n-1), the end at tau = 1) sit within O(1/n) of tau = 1, where u = e^(-(n-1)(1-tau))
// spreads them over (0, 1] for every n (docs/design.md §2.6). Every sample bounds theta2*.
double a_priori_scale(const Problem& problem, int samples) {
  const double k = arcverify::kappa(problem);
  const double inverse_degree = 1.0 / (problem.n - 1.0);
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= samples; ++i) {
    const double tau =
        i == samples ? 1.0 : std::pow(static_cast<double>(i) / samples, inverse_degree);
    bound = std::min(bound, largest_feasible_theta2_at(problem.n, k, tau));
  }
  return bound;
}

Formulation::Formulation(const Problem& problem, int uniform_nodes, int scale_samples)
    : n_(problem.n),
      kappa_(arcverify::kappa(problem)),
      scale_(a_priori_scale(problem, scale_samples)) {
  a2_ = (scale_ / kappa_) * (scale_ / kappa_);
  b2_ = (scale_ * scale_ / kappa_) * (scale_ * scale_ / kappa_);
  const int m = std::max(uniform_nodes, 2);
  for (int i = 0; i < m; ++i) {
    const Node node = make_node(i + 1 == m ? 1.0 : static_cast<double>(i) / (m - 1));
    // For n > 3 the constraint at tau = 0 is the constant -1 with a zero gradient: it is kept
    // out, since a zero row makes SLSQP's and AUGLAG's subproblems degenerate.
    if (node.alpha == 0.0 && node.beta == 0.0 && node.gamma == 0.0 && node.delta == 0.0) continue;
    nodes_.push_back(node);
  }
}

Formulation::Node Formulation::make_node(double tau) const {
  // theta'' t_f^2 = n(n-1) tau^(n-2) theta1 + (n-1)(n-2) tau^(n-3) theta2,
  // theta' t_f = n tau^(n-1) theta1 + (n-1) tau^(n-2) theta2.
  const int n = n_;
  return {tau, n * (n - 1.0) * std::pow(tau, n - 2), (n - 1.0) * (n - 2.0) * std::pow(tau, n - 3),
          n * std::pow(tau, n - 1), (n - 1.0) * std::pow(tau, n - 2)};
}

bool Formulation::has_node(double tau) const {
  return std::any_of(nodes_.begin(), nodes_.end(), [&](const Node& d) { return d.tau == tau; });
}

void Formulation::add_node(double tau) {
  nodes_.push_back(make_node(tau));
}

double Formulation::inequality(int j, const double* y) const {
  const Node& d = nodes_[j];
  const double l1 = d.alpha * y[0] + d.beta * y[1];
  const double l2 = d.gamma * y[0] + d.delta * y[1];
  return a2_ * l1 * l1 + b2_ * l2 * l2 * l2 * l2 - 1.0;
}

std::array<double, 2> Formulation::inequality_gradient(int j, const double* y) const {
  const Node& d = nodes_[j];
  const double l1 = d.alpha * y[0] + d.beta * y[1];
  const double l2 = d.gamma * y[0] + d.delta * y[1];
  const double u = 2.0 * a2_ * l1;
  const double v = 4.0 * b2_ * l2 * l2 * l2;
  return {u * d.alpha + v * d.gamma, u * d.beta + v * d.delta};
}

std::array<double, 3> Formulation::inequality_hessian(int j, const double* y) const {
  const Node& d = nodes_[j];
  const double l2 = d.gamma * y[0] + d.delta * y[1];
  const double u = 2.0 * a2_;
  const double v = 12.0 * b2_ * l2 * l2;
  return {u * d.alpha * d.alpha + v * d.gamma * d.gamma,
          u * d.alpha * d.beta + v * d.gamma * d.delta,
          u * d.beta * d.beta + v * d.delta * d.delta};
}

double Formulation::inequality_1d(int j, double y2) const {
  const auto y = expand_1d(y2);
  return inequality(j, y.data());
}

double Formulation::inequality_1d_derivative(int j, double y2) const {
  const auto y = expand_1d(y2);
  const auto g = inequality_gradient(j, y.data());
  return -(n_ - 1.0) / n_ * g[0] + g[1];
}

}  // namespace arcverify

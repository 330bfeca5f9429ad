#include "general_formulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcverify::detail {

GeneralFormulation::GeneralFormulation(int degree, double kappa, int uniform_nodes)
    : basis_(degree), kappa_(kappa), scale_(std::min(kappa, std::sqrt(kappa))) {
  a_ = (scale_ / kappa_) * (scale_ / kappa_);
  b_ = (scale_ * scale_ / kappa_) * (scale_ * scale_ / kappa_);
  const int count = std::max(uniform_nodes, 2);
  for (int i = 0; i < count; ++i) add_node(i + 1 == count ? 1.0 : double(i) / (count - 1));
}

bool GeneralFormulation::has_node(double tau) const {
  return std::find(tau_.begin(), tau_.end(), tau) != tau_.end();
}

void GeneralFormulation::add_node(double tau) {
  Eigen::VectorXd q(size()), p(size());
  basis_.rows(tau, q, p);
  tau_.push_back(tau);
  q_.push_back(std::move(q));
  p_.push_back(std::move(p));
}

double GeneralFormulation::constraint(int j, const Eigen::VectorXd& y) const {
  const double pv = p_[j].dot(y), qv = q_[j].dot(y);
  return a_ * pv * pv + b_ * qv * qv * qv * qv - 1.0;
}

Eigen::VectorXd GeneralFormulation::constraint_gradient(int j, const Eigen::VectorXd& y) const {
  const double pv = p_[j].dot(y), qv = q_[j].dot(y);
  return 2.0 * a_ * pv * p_[j] + 4.0 * b_ * qv * qv * qv * q_[j];
}

void GeneralFormulation::add_constraint_hessian(int j, const Eigen::VectorXd& y, double weight,
                                                Eigen::MatrixXd& h) const {
  const double qv = q_[j].dot(y);
  h.noalias() += weight * 2.0 * a_ * p_[j] * p_[j].transpose();
  h.noalias() += weight * 12.0 * b_ * qv * qv * q_[j] * q_[j].transpose();
}

Eigen::VectorXd GeneralFormulation::start() const {
  // r = A: Q = A tau (1 - tau), max |P| = A, max Q = A / 4.
  const double amplitude = 0.5 * std::min(kappa_, 4.0 * std::sqrt(kappa_));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
  y(0) = amplitude / scale_;
  return y;
}

namespace {

// The nodes of the witness: every node whose multiplier is above the floor, and every k-th node
// with the floor, k such that at least m - 1 distinct nodes carry weight (a quadratic part
// positive definite); the other nodes only loosen the bound (their g_j < 0 adds mu_j g_j < 0 to
// L) and cost time.
std::vector<int> witness_nodes(const Eigen::VectorXd& mu, double floor, int variables) {
  const auto count = static_cast<int>(mu.size());
  const int stride = std::max(1, count / (variables + 2));
  std::vector<int> out;
  for (int j = 0; j < count; ++j) {
    if (mu(j) > floor || j % stride == 0) out.push_back(j);
  }
  return out;
}

}  // namespace

DualWitness GeneralFormulation::dual_witness(const Eigen::VectorXd& y0,
                                             const Eigen::VectorXd& mu_in) const {
  DualWitness w{scale_, {}, {}, {}};
  if (mu_in.size() != node_count() || !mu_in.allFinite() || !y0.allFinite()) return w;
  const double floor = 1e-9 * std::max(mu_in.maxCoeff(), 1e-300);
  const std::vector<int> use = witness_nodes(mu_in, floor, size());
  w.mu.resize(static_cast<Eigen::Index>(use.size()));
  for (std::size_t i = 0; i < use.size(); ++i) {
    w.nodes.push_back(tau_[use[i]]);
    w.mu(static_cast<Eigen::Index>(i)) = std::max(mu_in(use[i]), floor);
  }
  const int n = size();
  auto lagrangian = [&](const Eigen::VectorXd& y) {
    double value = objective(y);
    for (std::size_t i = 0; i < use.size(); ++i) value += w.mu(i) * constraint(use[i], y);
    return value;
  };
  Eigen::VectorXd y = y0, gradient(n);
  double value = lagrangian(y);
  for (int iteration = 0; iteration < 50; ++iteration) {
    gradient = objective_gradient();
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < use.size(); ++i) {
      gradient += w.mu(i) * constraint_gradient(use[i], y);
      add_constraint_hessian(use[i], y, w.mu(i), hessian);
    }
    const Eigen::VectorXd step = hessian.ldlt().solve(-gradient);
    double t = 1.0, next = lagrangian(y + step);
    while (next > value && t > 1e-12) t *= 0.5, next = lagrangian(y + t * step);
    if (!(next <= value)) break;
    y += t * step;
    const bool converged = value - next <= 1e-15 * std::abs(value);
    value = next;
    if (converged) break;
  }
  w.y = y;
  return w;
}

double GeneralFormulation::estimated_dual_bound(const DualWitness& w) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (w.y.size() != size() || w.mu.size() != static_cast<Eigen::Index>(w.nodes.size())) return inf;
  const int n = size();
  Eigen::MatrixXd quadratic = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd gradient = objective_gradient(), q(n), p(n);
  double value = objective(w.y), terms = std::abs(value);
  for (std::size_t i = 0; i < w.nodes.size(); ++i) {
    basis_.rows(w.nodes[i], q, p);
    const double mu = w.mu(static_cast<Eigen::Index>(i)), pv = p.dot(w.y), qv = q.dot(w.y);
    const double g = a_ * pv * pv + b_ * qv * qv * qv * qv - 1.0;
    quadratic += mu * 2.0 * a_ * p * p.transpose();
    gradient += mu * (2.0 * a_ * pv * p + 4.0 * b_ * qv * qv * qv * q);
    value += mu * g;
    terms += mu * (std::abs(g) + 1.0);
  }
  const double sigma = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(quadratic).eigenvalues()(0);
  if (!(sigma > 0)) return inf;
  // Rounding in the sum: a few units of the largest term's size per node.
  const double lower =
      value - gradient.squaredNorm() / (2.0 * sigma) -
      4.0 * static_cast<double>(w.nodes.size()) * std::numeric_limits<double>::epsilon() * terms;
  return std::isfinite(lower) ? -lower / 6.0 * scale_ : inf;
}

Eigen::VectorXd GeneralFormulation::estimate_multipliers(const Eigen::VectorXd& y) const {
  std::vector<int> active;
  for (int j = 0; j < node_count(); ++j) {
    if (constraint(j, y) >= -1e-4) active.push_back(j);
  }
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(node_count());
  if (active.empty()) return mu;
  Eigen::MatrixXd jac(size(), static_cast<Eigen::Index>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) jac.col(k) = constraint_gradient(active[k], y);
  const Eigen::VectorXd solved = jac.completeOrthogonalDecomposition().solve(-objective_gradient());
  for (std::size_t k = 0; k < active.size(); ++k) mu(active[k]) = std::max(0.0, solved(k));
  return mu;
}

}  // namespace arcverify::detail

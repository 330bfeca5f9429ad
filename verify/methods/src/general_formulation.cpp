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

DualWitness GeneralFormulation::dual_witness(const Eigen::VectorXd& y0,
                                             const Eigen::VectorXd& mu_in) const {
  DualWitness w{scale_, tau_, {}, {}};
  if (mu_in.size() != node_count() || !mu_in.allFinite() || !y0.allFinite()) return w;
  const double floor = 1e-9 * std::max(mu_in.maxCoeff(), 1e-300);
  w.mu = mu_in.cwiseMax(floor);
  const int n = size();
  auto lagrangian = [&](const Eigen::VectorXd& y) {
    double value = objective(y);
    for (int j = 0; j < node_count(); ++j) value += w.mu(j) * constraint(j, y);
    return value;
  };
  Eigen::VectorXd y = y0, gradient(n);
  double value = lagrangian(y);
  for (int iteration = 0; iteration < 50; ++iteration) {
    gradient = objective_gradient();
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < node_count(); ++j) {
      gradient += w.mu(j) * constraint_gradient(j, y);
      add_constraint_hessian(j, y, w.mu(j), hessian);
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
  if (w.y.size() != size() || w.mu.size() != node_count()) return inf;
  const int n = size();
  Eigen::MatrixXd quadratic = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < node_count(); ++j) {
    quadratic += w.mu(j) * 2.0 * a_ * p_[j] * p_[j].transpose();
  }
  const double sigma = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(quadratic).eigenvalues()(0);
  if (!(sigma > 0)) return inf;
  Eigen::VectorXd gradient = objective_gradient();
  double value = objective(w.y), terms = std::abs(value);
  for (int j = 0; j < node_count(); ++j) {
    gradient += w.mu(j) * constraint_gradient(j, w.y);
    value += w.mu(j) * constraint(j, w.y);
    terms += w.mu(j) * (std::abs(constraint(j, w.y)) + 1.0);
  }
  // Rounding in the sum: a few units of the largest term's size per node.
  const double lower = value - gradient.squaredNorm() / (2.0 * sigma) -
                       4.0 * node_count() * std::numeric_limits<double>::epsilon() * terms;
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

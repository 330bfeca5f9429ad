#include "nlopt_callbacks.hpp"

#include <limits>

namespace arcverify::detail {

double nlopt_objective_2d(unsigned, const double* y, double* grad, void* data) {
  auto* cb = static_cast<NloptCallback*>(data);
  ++cb->evaluations;
  if (grad) {
    const auto g = cb->f->objective_gradient();
    grad[0] = g[0];
    grad[1] = g[1];
  }
  return cb->f->objective(y);
}

double nlopt_equality_2d(unsigned, const double* y, double* grad, void* data) {
  auto* cb = static_cast<NloptCallback*>(data);
  if (grad) {
    const auto g = cb->f->equality_gradient();
    grad[0] = g[0];
    grad[1] = g[1];
  }
  return cb->f->equality(y);
}

void nlopt_inequalities_2d(unsigned m, double* result, unsigned, const double* y, double* grad,
                           void* data) {
  auto* cb = static_cast<NloptCallback*>(data);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = cb->f->inequality(static_cast<int>(j), y);
    if (grad) {
      const auto g = cb->f->inequality_gradient(static_cast<int>(j), y);
      grad[2 * static_cast<std::size_t>(j)] = g[0];
      grad[2 * static_cast<std::size_t>(j) + 1] = g[1];
    }
  }
}

double nlopt_inequality_1d_scalar(unsigned, const double* y, double* grad, void* data) {
  const auto* ref = static_cast<NloptNodeRef*>(data);
  if (grad) grad[0] = ref->cb->f->inequality_1d_derivative(ref->node, y[0]);
  return ref->cb->f->inequality_1d(ref->node, y[0]);
}

double nlopt_objective_1d(unsigned, const double* y, double* grad, void* data) {
  ++static_cast<NloptCallback*>(data)->evaluations;
  if (grad) grad[0] = -1.0;
  return -y[0];
}

void nlopt_inequalities_1d(unsigned m, double* result, unsigned, const double* y, double* grad,
                           void* data) {
  auto* cb = static_cast<NloptCallback*>(data);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = cb->f->inequality_1d(static_cast<int>(j), y[0]);
    if (grad) grad[j] = cb->f->inequality_1d_derivative(static_cast<int>(j), y[0]);
  }
}

// The node constraints of the one-variable form as one: their maximum. Every c_j is convex and
// increasing in y > 0, so max_j c_j <= 0 is the same feasible set (y up to the smallest root)
// and the maximum is convex too; its derivative is that of the node attaining it. MMA needs
// this at the switch, where two nodes bind at the same y: with them apart, its dual subproblem
// is degenerate (only the multipliers' sum is determined) and takes seconds a case.
double nlopt_node_maximum_1d(unsigned, const double* y, double* grad, void* data) {
  const auto* cb = static_cast<NloptCallback*>(data);
  int at = 0;
  double most = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < cb->f->node_count(); ++j) {
    if (const double c = cb->f->inequality_1d(j, y[0]); c > most) most = c, at = j;
  }
  if (grad) grad[0] = cb->f->inequality_1d_derivative(at, y[0]);
  return most;
}

}  // namespace arcverify::detail

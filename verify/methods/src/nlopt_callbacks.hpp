#pragma once
// Internal: NLopt's callbacks for the shared formulation (formulation.hpp), in its two-variable
// form (objective, the equality, the node inequalities as one vector constraint) and its
// one-variable form (equality eliminated; the nodes as a vector, one at a time, or as their
// maximum). They only do arithmetic on valid data: nothing in them can throw through NLopt's C
// code.
#include <vector>

#include "arcverify/methods/formulation.hpp"

namespace arcverify::detail {

struct NloptCallback;
// One node constraint on its own, for algorithms that take no vector constraint (GN_AGS).
struct NloptNodeRef {
  NloptCallback* cb;
  int node;
};

// The data every callback gets.
struct NloptCallback {
  const Formulation* f;
  long long evaluations = 0;
  std::vector<NloptNodeRef> nodes;  // kept alive for NLopt while it runs
};

// Two variables: data is an NloptCallback.
double nlopt_objective_2d(unsigned, const double* y, double* grad, void* data);
double nlopt_equality_2d(unsigned, const double* y, double* grad, void* data);
void nlopt_inequalities_2d(unsigned m, double* result, unsigned, const double* y, double* grad,
                           void* data);
// One variable: data is an NloptCallback, but for the scalar node constraint (an NloptNodeRef).
double nlopt_objective_1d(unsigned, const double* y, double* grad, void* data);
void nlopt_inequalities_1d(unsigned m, double* result, unsigned, const double* y, double* grad,
                           void* data);
double nlopt_inequality_1d_scalar(unsigned, const double* y, double* grad, void* data);
// The node constraints as one, their maximum (option node_constraints = max).
double nlopt_node_maximum_1d(unsigned, const double* y, double* grad, void* data);

}  // namespace arcverify::detail

#pragma once
// The semi-infinite constraint done properly (DESIGN §2): solve on the node set, find the worst
// point of the continuous interval with the certified maximum, add it as a node and re-solve
// from the last point, up to a bound on rounds. Shared by every optimizer adapter.
#include <array>
#include <functional>
#include <string>

#include "arcverify/solver/result.hpp"
#include "arcverify/verify/formulation.hpp"

namespace arcverify {

struct ExchangeOptions {
  int nodes = 16;                  // initial uniform nodes, both ends included
  int max_rounds = 20;             // solves at most
  double feasibility_tol = 1e-10;  // certified max |a|/Phi may exceed 1 by this [-]
  double start = 0.5;              // first point: theta2 = start * U, at rest at the end [-]
  // At the optimum of this problem the constraint is active (the objective grows with theta2
  // along v(t_f) = 0, and |a| with |theta2|): a point whose certified max |a|/Phi is below
  // 1 - active_tol is not optimal, whatever the solver said [-].
  double active_tol = 1e-8;
  // Add the start point's worst tau as a node before the first solve. Ipopt: 134 -> 64
  // iterations over the benchmark cases. SLSQP: off, it then stops on roundoff on a few
  // velocity-peak cases (n = 21, kappa ~ 3e4) that it solves without.
  bool start_exchange = false;
};

// What one solve on a fixed node set reports; the adapter only translates.
struct InnerOutcome {
  Status status = Status::failed;     // the solver's own verdict, mapped
  std::string message;                // the solver's text
  std::array<double, 2> y{0.0, 0.0};  // the point, in the formulation's variables
  bool point_usable = false;          // y holds a point worth judging (even after a failure)
  // The solver stopped abnormally (roundoff, line-search failure) after writing y: the point
  // is judged by the certified check alone (DESIGN §2).
  bool judge_point = false;
  long long iterations = 0;
  long long evaluations = 0;
};

using InnerSolve = std::function<InnerOutcome(const Formulation&, const std::array<double, 2>&)>;

// Runs the exchange; fills every field of the result except method, options and wall time.
MethodResult solve_with_exchange(const Problem& problem, const ExchangeOptions& options,
                                 const InnerSolve& solve);

}  // namespace arcverify

#pragma once
// The semi-infinite constraint done properly (docs/design.md §2.6): solve on the node set, find the
// worst point of the continuous interval with the certified maximum, add it as a node and re-solve
// from the last point, up to a bound on rounds. Shared by every optimizer adapter.
#include <array>
#include <functional>
#include <string>

#include "arcverify/methods/exchange_options.hpp"
#include "arcverify/methods/formulation.hpp"
#include "arcverify/results/method_result.hpp"

namespace arcverify {

// What one solve on a fixed node set reports; the adapter only translates.
struct InnerOutcome {
  Status status = Status::failed;     // the solver's own verdict, mapped
  std::string message;                // the solver's text
  std::array<double, 2> y{0.0, 0.0};  // the point, in the formulation's variables
  bool point_usable = false;          // y holds a point worth judging (even after a failure)
  // The solver stopped abnormally (roundoff, line-search failure) after writing y: the point
  // is judged by the certified check alone (docs/design.md §2.6).
  bool judge_point = false;
  long long iterations = 0;
  long long evaluations = 0;
};

using InnerSolve = std::function<InnerOutcome(const Formulation&, const std::array<double, 2>&)>;

// Runs the exchange; fills every field of the result except method, options and wall time.
MethodResult solve_with_exchange(const Problem& problem, const ExchangeOptions& options,
                                 const InnerSolve& solve);

}  // namespace arcverify

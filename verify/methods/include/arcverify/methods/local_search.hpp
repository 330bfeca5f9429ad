#pragma once
// A derivative-free local maximizer over a box, for a search that is not a method (the hunt's
// refinement, docs/design.md §4.10): NLopt's BOBYQA behind a plain function, since this room is
// the only one that includes NLopt's headers (§3). The objective is called once per point, in
// order, so a caller may count, record or replay every evaluation; nothing is thrown through
// NLopt (an exception of the objective stops the search and is rethrown after NLopt returns).
#include <functional>
#include <vector>

namespace arcverify {

struct LocalSearchOptions {
  int max_evaluations = 40;     // calls of the objective, at most
  double initial_step = 0.1;    // in the box's units, per coordinate
  double relative_xtol = 1e-4;  // stops when a step moves every coordinate less than this
};

// The objective at x; it sets `stop` when it wants no more evaluations (its budget ran out).
using LocalObjective = std::function<double(const std::vector<double>& x, bool& stop)>;

// Maximizes `objective` from `start` within [lower, upper]; returns the best point it saw.
std::vector<double> maximize_locally(const LocalObjective& objective, std::vector<double> start,
                                     const std::vector<double>& lower,
                                     const std::vector<double>& upper,
                                     const LocalSearchOptions& options);

}  // namespace arcverify

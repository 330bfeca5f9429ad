#pragma once
// The paper's formula exactly as printed, errata included (docs/design.md §2.2), so that a report
// can show per erratum where the printed formula departs from the corrected one.
#include <optional>

#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct PrintedForm : TwoTermPoint {
  // n = 3, 4, 5 only: the printed example's s(t_f), eqs. (12), (16), (19) [m].
  std::optional<double> example_s_max;
};

// Eqs. (8a)-(10) exactly as printed: the second bound is sqrt(Phi/c) (-1/(n-1)) / t_f^(n-3),
// negative, so min() picks it; derived from (lambda1, lambda2). Throws InvalidInput for a
// problem outside the domain (validate).
PrintedForm paper_printed(const Problem& problem);

}  // namespace arcverify

#pragma once
// The paper's formula exactly as printed, errata included (DESIGN §1), so that a report can show
// per erratum where the printed formula departs from the corrected one.
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

// Eqs. (8a)-(10) exactly as printed: the second bound is sqrt(Phi/c) (-1/(n-1)) / t_f^(n-3).
// For n = 3, 4, 5 example_s_max holds the printed examples (12), (16), (19).
MethodResult paper_printed(const Problem& problem);

}  // namespace arcverify

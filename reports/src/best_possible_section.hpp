#pragma once
// The report's "How far from the best possible" (DESIGN §7): per n, the two-term optimum and
// the best polynomial of degree n as shares of the physical limit, over kappa and at the
// paper's example, and the best n inside the two-term family.
#include "arcverify/compare/comparison.hpp"
#include "document.hpp"

namespace arcverify::reports {

// Adds nothing where the results hold no physical_limit rows.
void best_possible_section(Document& doc, const Comparison& comparison);

}  // namespace arcverify::reports

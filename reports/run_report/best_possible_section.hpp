#pragma once
// The report's "How far from the best possible" (docs/design.md §4.6): per n, the two-term optimum
// and the best polynomial of degree n as shares of the physical limit, over kappa and at the
// paper's example, and the best n inside the two-term family.
// Also its plot: s / s_limit against kappa, a line per n and family.
#include <optional>

#include "arcverify/compare/comparison.hpp"
#include "document.hpp"
#include "plots.hpp"

namespace arcverify::reports {

// Whether the results hold a physical limit to compare with (else neither section nor plot).
bool has_best_possible(const Comparison& comparison);

// Adds nothing where has_best_possible is false.
void best_possible_section(Document& doc, const Comparison& comparison);
std::optional<Plot> best_possible_plot(Plotter& plotter, const Comparison& comparison);

}  // namespace arcverify::reports

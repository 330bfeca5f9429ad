#pragma once
// One plot per trend figure: a line per method across runs (x: the run, labelled by date and
// revision), its steps marked, library-version changes as dashed lines on the axis.
#include <optional>

#include "arcverify/history/trend.hpp"
#include "plots.hpp"

namespace arcverify::reports {

std::optional<Plot> trend_plot(Plotter& plotter, const history::Trend& trend,
                               history::Figure figure);

// "12-15 2c30a12": the axis label of a run.
std::string run_label(const history::RunRecord& run);

}  // namespace arcverify::reports

#pragma once
// trend.md and trend.html (self-contained, gnuplot SVG) from the history store: per method,
// across the stored runs of one grid, the ok rate, worst error, worst violation and median
// time, with steps marked and library-version changes on the axis (docs/design.md §7).
#include <string>
#include <vector>

namespace arcverify::reports {

struct TrendOptions {
  std::string db;         // the history store
  std::string out_dir;    // where trend.md and trend.html go
  std::string grid_hash;  // empty: the latest run's grid
  int last = 0;           // > 0: only the last that many runs
};

struct TrendOutcome {
  std::vector<std::string> latest_regressions;  // "method figure" the latest run makes worse
  std::string verdict;                          // one line
  bool plots_written = false;
  std::string plot_problem;
  std::vector<std::string> files;
};

// Throws InvalidInput for an unusable store, an unknown grid hash or an empty store.
TrendOutcome write_trend(const TrendOptions& options);

}  // namespace arcverify::reports

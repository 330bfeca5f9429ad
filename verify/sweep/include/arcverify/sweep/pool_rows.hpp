#pragma once
// A grid's cases x methods run by the sweep's worker pool (docs/design.md §4.2), the rows kept in
// memory instead of streamed to a run directory: for a caller that judges small batches as they
// come (the hunt, §4.10). The same workers, the same crash and timeout policy as a sweep's.
#include <vector>

#include "arcverify/results/result_line.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

// Every (case, method) of `grid` with `jobs` worker processes; rows in the grid's order, case by
// case, each case's methods in the grid's order. Throws std::runtime_error for an internal
// failure (a worker's line that does not parse).
std::vector<ResultRow> run_in_pool(const Grid& grid, int jobs);

}  // namespace arcverify

#pragma once
// The series a hunt is a run of in the history store (docs/design.md §4.10, §7): its "grid".
// Hunts of one series searched the same box of the same grid for the same methods with the same
// budget, so each method's best badness is comparable night over night; the seed is not part of
// it (every night takes a fresh one).
#include <string>

#include "arcverify/hunt/hunt.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

struct HuntSeries {
  std::string source;  // "hunt:" and the grid's source ("hunt:default", "hunt:grids/x.toml")
  // "hunt-" and 16 hex digits: FNV-1a of the box, the hunted methods, --evaluations, --budget-s
  // and the grid's hash (which covers the options, tolerances and candidates that judge a case).
  std::string hash;
};

HuntSeries hunt_series(const Grid& grid, const HuntOptions& options);

}  // namespace arcverify

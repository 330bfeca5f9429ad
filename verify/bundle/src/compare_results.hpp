#pragma once
// Internal to reproduce: the recorded results file against the one made here, pair by pair in
// the order of the shard's cases (r.shard), both read through ordered_results.hpp in bounded
// memory: fills r.counts, r.per_method and r.differences (r.unavailable names the candidates
// whose missing results are explained). The sorted runs go to OUT_DIR/.reproduce-sort, removed
// after.
#include <string>

#include "arcverify/bundle/reproduce.hpp"
#include "ordered_results.hpp"

namespace arcverify::bundle::detail {

void compare_results(Reproduction& r, const Grid& grid, const std::string& recorded_path,
                     const std::string& now_path, const std::string& out_dir,
                     std::size_t run_bytes = limits::reproduce_sort_run_bytes);

}  // namespace arcverify::bundle::detail

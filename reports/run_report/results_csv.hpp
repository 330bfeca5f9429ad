#pragma once
// results.csv: every (case, method) with its errors against the reference and its flag counts.
#include <string>

#include "arcverify/compare/comparison.hpp"
#include "flag_reproduce_command.hpp"

namespace arcverify::reports {

// Throws std::runtime_error naming the file when it cannot be written; PATH is then as it was.
// The last column, reproduce, holds the command that re-runs a flagged row and judges it
// (flag_reproduce_command.hpp); empty for a row without flags.
void write_results_csv(const std::string& path, const Comparison& comparison,
                       const ReproduceContext& reproduce);

}  // namespace arcverify::reports

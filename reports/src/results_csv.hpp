#pragma once
// results.csv: every (case, method) with its errors against the reference and its flag counts.
#include <string>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::reports {

// Throws std::runtime_error naming the file when it cannot be written; PATH is then as it was.
void write_results_csv(const std::string& path, const Comparison& comparison);

}  // namespace arcverify::reports

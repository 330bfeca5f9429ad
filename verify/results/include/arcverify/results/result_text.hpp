#pragma once
// One line of results.jsonl written straight to text, for the sweep's workers: the same JSON as
// result_line(...).dump() (the same keys in the same order, the same values), without building
// a Json document first, which cost the fastest methods more than the methods themselves.
#include <string>

#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

// Appends the line (no newline) to out.
void append_result_text(std::string& out, const std::string& case_id, const Problem& problem,
                        const MethodResult& result);

}  // namespace arcverify

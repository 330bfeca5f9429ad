#pragma once
// One line of results.jsonl: the case's id, the case, and the fields of the method's result.
#include <string>
#include <vector>

#include "arcverify/results/result_json.hpp"
#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

struct ResultRow {
  std::string case_id;
  Problem problem;
  MethodResult result;
};

Json result_line(const std::string& case_id, const Problem& problem, const MethodResult& result);
// Throws (nlohmann's exceptions) for a line without the fields of the contract.
ResultRow row_from_line(const Json& line);

// Every row of a results file, by the policy of scan_jsonl; a torn last line is left out (its
// result then counts as missing in a report). A second line for the same (case, method)
// is bad input (two sweeps wrote into one file), naming both lines.
std::vector<ResultRow> read_results(const std::string& path);

}  // namespace arcverify

#pragma once
// The result line: one line of results.jsonl, the case's id, the case, and the fields of the
// method's result (result_fields.hpp). Built here as a JSON document and read back; the sweep's
// workers write the same line straight to text (result_line_writer.hpp).
#include <functional>
#include <string>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct ResultRow {
  std::string case_id;
  Problem problem;
  MethodResult result;
};

// Which (case, method) a result line is of, for a reader that needs no more of it (a merge, a
// resume, a sort).
struct ResultKey {
  std::string case_id;
  std::string method;
};

Json result_line(const std::string& case_id, const Problem& problem, const MethodResult& result);
// Throws (nlohmann's exceptions) for a line without a string case_id and method.
ResultKey key_of_line(const Json& line);
// Throws (nlohmann's exceptions) for a line without the fields of the contract.
ResultRow row_from_line(const Json& line);

// Every row of a results file, by the policy of scan_jsonl; a torn last line is left out (its
// result then counts as missing in a report). A second line for the same (case, method)
// is bad input (two sweeps wrote into one file), naming both lines.
std::vector<ResultRow> read_results(const std::string& path);

// The same rows one at a time, for a reader that keeps less than all of them. `on_row` says
// whether its (case, method) is new; a repeat is bad input as in read_results.
using ResultRowSink = std::function<bool(ResultRow&& row)>;
void scan_results(const std::string& path, const ResultRowSink& on_row);

}  // namespace arcverify

#include "arcverify/results/result_line.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_set>

#include "arcverify/results/jsonl.hpp"

namespace arcverify {

Json result_line(const std::string& id, const Problem& problem, const MethodResult& r) {
  Json j{{"case_id", id}, {"case", case_to_json(problem)}};
  const Json fields = result_to_json(r);
  for (const auto& [key, value] : fields.items()) j[key] = value;
  return j;
}

ResultKey key_of_line(const Json& j) {
  return {j.at("case_id").get<std::string>(), j.at("method").get<std::string>()};
}

ResultRow row_from_line(const Json& j) {
  return {j.at("case_id").get<std::string>(), case_from_json(j.at("case")), result_from_json(j)};
}

// scan_results's rows, kept; scan_results names a repeat and the line of its first.
std::vector<ResultRow> read_results(const std::string& path) {
  std::vector<ResultRow> rows;
  std::unordered_set<std::string> seen;  // case id and method
  scan_results(path, [&](ResultRow&& row) {
    if (!seen.insert(row.case_id + '\x1f' + row.result.method).second) return false;
    rows.push_back(std::move(row));
    return true;
  });
  return rows;
}

void scan_results(const std::string& path, const ResultRowSink& on_row) {
  scan_jsonl(path, [&](const std::string&, const Json& j, long long) {
    ResultRow row = row_from_line(j);
    const std::string case_id = row.case_id, method = row.result.method;
    if (on_row(std::move(row))) return;
    // Where the first one was: a second scan, on this error's path only.
    long long first = 0;
    scan_jsonl(path, [&](const std::string&, const Json& k, long long line) {
      if (first == 0 && k.value("case_id", "") == case_id && k.value("method", "") == method) {
        first = line;
      }
    });
    throw std::invalid_argument(fmt::format(
        "duplicate result for case {} method {} (first at line {})", case_id, method, first));
  });
}

}  // namespace arcverify

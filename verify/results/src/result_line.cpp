#include "arcverify/results/result_line.hpp"

#include "arcverify/results/jsonl.hpp"

namespace arcverify {

Json result_line(const std::string& id, const Problem& problem, const MethodResult& r) {
  Json j{{"case_id", id}, {"case", case_to_json(problem)}};
  const Json fields = result_to_json(r);
  for (const auto& [key, value] : fields.items()) j[key] = value;
  return j;
}

ResultRow row_from_line(const Json& j) {
  return {j.at("case_id").get<std::string>(), case_from_json(j.at("case")), result_from_json(j)};
}

std::vector<ResultRow> read_results(const std::string& path, bool* torn_tail) {
  std::vector<ResultRow> rows;
  const JsonlScan scan = scan_jsonl(path, [&](const std::string&, const Json& j, long long) {
    rows.push_back(row_from_line(j));
  });
  if (torn_tail) *torn_tail = scan.torn_tail;
  return rows;
}

}  // namespace arcverify

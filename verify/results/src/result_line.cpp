#include "arcverify/results/result_line.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_map>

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

std::vector<ResultRow> read_results(const std::string& path) {
  std::vector<ResultRow> rows;
  std::unordered_map<std::string, long long> first_line;  // case id and method -> line
  scan_jsonl(path, [&](const std::string&, const Json& j, long long line) {
    ResultRow row = row_from_line(j);
    const auto [at, fresh] = first_line.emplace(row.case_id + '\x1f' + row.result.method, line);
    if (!fresh) {
      throw std::invalid_argument(
          fmt::format("duplicate result for case {} method {} (first at line {})", row.case_id,
                      row.result.method, at->second));
    }
    rows.push_back(std::move(row));
  });
  return rows;
}

}  // namespace arcverify

#include "arcverify/compare/case_judgement.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "arcverify/methods/catalogue.hpp"
#include "bound_checks.hpp"
#include "row_checks.hpp"

namespace arcverify {
namespace {

// Per case id: the place of its reference row among the rows, where that reference is ok. As
// compare's intake, the last row of the reference role speaks for its case.
std::map<std::string, std::optional<std::size_t>> references_of(
    const std::vector<ResultRow>& rows) {
  std::map<std::string, std::optional<std::size_t>> references;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& ref = references[rows[i].case_id];
    if (!has_role(rows[i].result.method, MethodRole::reference)) continue;
    ref = detail::not_ok_reason(rows[i].result).empty() ? std::optional<std::size_t>(i)
                                                        : std::nullopt;
  }
  return references;
}

void judge_bounds(const std::vector<ResultRow>& rows,
                  const std::map<std::string, std::optional<std::size_t>>& references,
                  const ToleranceOverrides& overrides, std::vector<Flag>& flags) {
  std::vector<std::pair<std::size_t, ResultRow>> bound_rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (has_role(rows[i].result.method, MethodRole::bound)) bound_rows.emplace_back(i, rows[i]);
  }
  if (bound_rows.empty()) return;
  const auto reference = [&](const std::string& id) -> std::optional<MethodResult> {
    const auto at = references.find(id);
    if (at == references.end() || !at->second) return std::nullopt;
    return rows[*at->second].result;
  };
  for (const auto& b : detail::check_bounds(bound_rows, reference, overrides)) {
    flags.push_back({b.of->case_id, b.of->problem, b.of->result.method, b.kind, b.detail, b.size,
                     b.tolerance, "", "", "", b.row});
  }
}

// The registry's marks, with compare's denominators (every result of the flag's method).
void mark(const std::vector<ResultRow>& rows, CaseJudgement& out) {
  std::map<std::string, long long> results;
  for (const auto& row : rows) ++results[row.result.method];
  out.known_flags = mark_known(out.flags, out.registry, results);
  out.new_flags = static_cast<long long>(out.flags.size()) - out.known_flags;
  for (auto& e : out.errors) e.flags = e.new_flags = 0;
  for (const auto& f : out.flags) {
    ++out.errors[f.row].flags;
    out.errors[f.row].new_flags += !f.known();
  }
}

}  // namespace

CaseJudgement judge_rows(const std::vector<ResultRow>& rows, const ToleranceOverrides& overrides,
                         std::vector<KnownFinding> registry) {
  CaseJudgement out;
  out.registry = std::move(registry);
  out.errors.resize(rows.size());
  const auto references = references_of(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& ref = references.at(rows[i].case_id);
    detail::RowUnderTest t{rows[i], i, out.errors[i], out.flags};
    detail::check_row(t, ref ? &rows[*ref].result : nullptr, overrides);
  }
  judge_bounds(rows, references, overrides, out.flags);
  mark(rows, out);
  return out;
}

}  // namespace arcverify

#include "summary_json.hpp"

#include <cmath>

#include "arcverify/compare/checks.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify::reports {
namespace {

Summary::MethodFigures method_figures(const MethodSummary& s) {
  Summary::MethodFigures f;
  f.results = s.results;
  f.ok = s.ok;
  f.worst_error = s.worst_error;
  f.median_error = s.median_error;
  f.worst_violation = s.worst_violation;
  f.median_time_s = s.median_time_s;
  f.total_time_s = s.total_time_s;
  f.new_flags = s.new_flags;
  f.known_flags = s.known_flags;
  f.proved = s.proved;
  f.tolerance_s_max = s.tolerance_s_max;
  f.tolerance_feasibility = s.tolerance_feasibility;
  return f;
}

}  // namespace

Summary::Flag flag_record(const Flag& f) {
  return {f.case_id,  f.problem,    f.method,    std::string(check_name(f.kind)),
          f.detail,   f.size,       f.tolerance, f.known(),
          f.known_id, f.over_bound, std::nullopt};
}

Summary summary_of(const Comparison& cmp, const Manifest& manifest, const std::string& verdict,
                   const ToleranceOverrides& overrides) {
  Summary summary;
  summary.verdict = verdict;
  summary.new_flags = cmp.new_flags;
  summary.known_flags = cmp.known_flags;
  summary.results = static_cast<long long>(cmp.rows.size());
  for (const auto& m : cmp.method_order) {
    summary.methods.emplace_back(m, method_figures(cmp.methods.at(m)));
  }
  for (const auto& f : cmp.flags) summary.flags.push_back(flag_record(f));
  for (const auto& k : cmp.registry) {
    summary.registry.push_back(
        {k.id, k.reason, k.matched, bound_text(k), k.allowed, k.exceeded, k.stale});
  }
  summary.tolerances = tolerances_from_json(tolerances_json(overrides), "the table of checks");
  summary.manifest = manifest;
  return summary;
}

}  // namespace arcverify::reports

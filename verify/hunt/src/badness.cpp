#include "arcverify/hunt/badness.hpp"

#include <algorithm>
#include <cmath>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"

namespace arcverify {
namespace {

// log10(size / tolerance), or nothing (the floor) where the ratio is not a positive number.
double term(double size, double tolerance) {
  if (!(std::isfinite(size) && tolerance > 0.0 && size > 0.0)) return hunt_badness::floor_badness;
  return std::max(std::log10(size / tolerance), hunt_badness::floor_badness);
}

// The measured checks of the row, below their tolerances as well as above.
double measured_badness(const ComparedRow& row, const ToleranceOverrides& tolerances) {
  const RowErrors& e = row.errors;
  const MethodTolerance tol = effective_tolerance(row.result.method, tolerances);
  return std::max({term(e.s_max_rel, tol.s_max_rel), term(e.lambda1_rel, tol.s_max_rel),
                   term(e.lambda2_rel, tol.s_max_rel), term(e.violation, tol.feasibility),
                   term(e.end_velocity_rel, check_tol::end_velocity_rel)});
}

double flag_badness(const Flag& f) {
  if (!(std::isfinite(f.size) && std::isfinite(f.tolerance) && f.tolerance > 0.0)) {
    return hunt_badness::verdict_badness;
  }
  // A flag fires on size > tolerance; the term is then positive, but never rounds to zero.
  return std::max(term(f.size, f.tolerance), 1e-12);
}

void raise(MethodVerdict& v, const Flag& f) {
  const double b = flag_badness(f);
  if (v.kind.empty() || b > v.badness) {
    v.badness = std::max(v.badness, b);
    v.kind = std::string(check_name(f.kind));
    v.known = f.known();
  }
}

}  // namespace

std::vector<std::vector<MethodVerdict>> judge_cases(const std::vector<JudgedCase>& cases,
                                                    const ToleranceOverrides& tolerances,
                                                    const std::vector<KnownFinding>& registry) {
  std::vector<ResultRow> rows;
  std::vector<std::size_t> case_of;  // row -> its case
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::string id = case_id(cases[c].problem);
    for (const auto& r : cases[c].results) {
      rows.push_back({id, cases[c].problem, r});
      case_of.push_back(c);
    }
  }
  const Comparison cmp = compare(rows, tolerances, registry);
  std::vector<std::vector<MethodVerdict>> verdicts(cases.size());
  std::vector<std::pair<std::size_t, std::size_t>> verdict_of(rows.size(), {SIZE_MAX, 0});
  std::size_t index = 0;
  for (const ComparedRow& row : cmp.rows) {
    const std::size_t c = case_of[index];
    if (!has_role(row.result.method, MethodRole::reference)) {
      verdict_of[index] = {c, verdicts[c].size()};
      verdicts[c].push_back(
          {row.result.method, std::min(measured_badness(row, tolerances), 0.0), "", false});
    }
    ++index;
  }
  for (const Flag& f : cmp.flags) {
    if (f.kind == CheckKind::consistency) continue;  // compares cases, not one
    const std::size_t c = case_of[f.row];
    if (has_role(f.method, MethodRole::reference)) {
      for (auto& v : verdicts[c]) raise(v, f);
    } else {
      raise(verdicts[c][verdict_of[f.row].second], f);
    }
  }
  return verdicts;
}

std::vector<MethodVerdict> judge_case(const Problem& problem,
                                      const std::vector<MethodResult>& results,
                                      const ToleranceOverrides& tolerances,
                                      const std::vector<KnownFinding>& registry) {
  return judge_cases({{problem, results}}, tolerances, registry).front();
}

}  // namespace arcverify

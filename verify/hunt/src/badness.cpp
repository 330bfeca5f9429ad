#include "arcverify/hunt/badness.hpp"

#include <algorithm>
#include <cmath>

#include "arcverify/compare/case_judgement.hpp"
#include "arcverify/compare/check_tolerances.hpp"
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
double measured_badness(const std::string& method, const RowErrors& e,
                        const ToleranceOverrides& tolerances) {
  const MethodTolerance tol = effective_tolerance(method, tolerances);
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
  const CaseJudgement judged = judge_rows(rows, tolerances, registry);
  std::vector<std::vector<MethodVerdict>> verdicts(cases.size());
  std::vector<std::size_t> verdict_of(rows.size(), SIZE_MAX);  // row -> its verdict in its case
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string& method = rows[i].result.method;
    if (has_role(method, MethodRole::reference)) continue;
    const std::size_t c = case_of[i];
    verdict_of[i] = verdicts[c].size();
    verdicts[c].push_back(
        {method, std::min(measured_badness(method, judged.errors[i], tolerances), 0.0), "", false});
  }
  // The judgement raises no consistency flag: it compares cases, not one.
  for (const Flag& f : judged.flags) {
    const std::size_t c = case_of[f.row];
    if (has_role(f.method, MethodRole::reference)) {
      for (auto& v : verdicts[c]) raise(v, f);
    } else {
      raise(verdicts[c][verdict_of[f.row]], f);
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

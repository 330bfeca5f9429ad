#pragma once
// The badness of a method's result on one case (docs/design.md §4.10): the one table of checks
// (§5) read as a number, so that a search can climb towards a flag before it earns one.
//
//   badness = max over the row's measured checks (s_max, lambda1, lambda2 errors against
//             certified, the violation, v(t_f)) of log10(size / tolerance), each with its
//             named tolerance; and for each flag the comparison raises on the row,
//             log10(size / tolerance), or verdict_badness for a flag without a size (a
//             status that is not ok, a different active bound, an unproved interval) or with
//             a size that is not finite.
//
// A check fires exactly when size > tolerance, so badness > 0 exactly when the row earns a
// flag; below that it says how close the row came (1e-3 of its tolerance: -3).
#include <string>
#include <vector>

#include "arcverify/compare/known_findings.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

namespace hunt_badness {
// Of a flag that has no finite size: a verdict, worse than any error within 1e3 of tolerance.
inline constexpr double verdict_badness = 3.0;
// Of a row whose every error is zero (or none is defined): the bottom of the scale.
inline constexpr double floor_badness = -20.0;
}  // namespace hunt_badness

struct MethodVerdict {
  std::string method;
  double badness = hunt_badness::floor_badness;
  std::string kind;    // the check whose term is largest; empty when no flag is raised
  bool known = false;  // that flag is expected by the registry (known, not new)
};

// Judges `results` (the reference's first, then the methods') of one case with the judgement
// `solve --check` uses (judge_rows, case_judgement.hpp), and returns one verdict per method other
// than the reference, in their order. The reference's own flags (unproved, reference) go to every
// method's verdict: a case the reference cannot judge is a case to report.
std::vector<MethodVerdict> judge_case(const Problem& problem,
                                      const std::vector<MethodResult>& results,
                                      const ToleranceOverrides& tolerances,
                                      const std::vector<KnownFinding>& registry);

// The same for several cases in one judgement (the registry's bounds count over them all), each
// case judged as alone: the consistency check, which compares cases with each other, is not made.
struct JudgedCase {
  Problem problem;
  std::vector<MethodResult> results;  // the reference's first
};
std::vector<std::vector<MethodVerdict>> judge_cases(const std::vector<JudgedCase>& cases,
                                                    const ToleranceOverrides& tolerances,
                                                    const std::vector<KnownFinding>& registry);

}  // namespace arcverify

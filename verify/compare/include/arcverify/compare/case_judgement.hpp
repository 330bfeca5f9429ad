#pragma once
// The judgement of one case, or a few (docs/design.md §4.5, §5): the comparison's row checks and
// bound checks, then the registry of known findings, on rows held in memory. It is what
// `compare` does to the same rows without what a run's comparison adds for its report: no spill
// file, no method summaries and their order statistics, no stale entries, and no consistency
// check, which compares cases with each other. For callers that judge a case at a time and
// need the flags at once (`solve --check`, the hunt): its cost grows with the rows, with no
// fixed cost made for a run of millions.
//
// Its flags are compare's flags on the same rows, in the same order, with the same marks, but
// consistency (test_compare): the row checks are the same functions (row_checks.hpp), and the
// registry counts each entry's matches over the rows judged together, as compare does over a
// run, with the same per-method result counts behind max_share.
#include <vector>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/compare/known_findings.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/result_line.hpp"

namespace arcverify {

struct CaseJudgement {
  std::vector<RowErrors> errors;       // per row, in the order given, with its flag counts
  std::vector<Flag> flags;             // the row checks' in row order, then the bound checks'
  std::vector<KnownFinding> registry;  // with this judgement's match counts
  long long new_flags = 0;
  long long known_flags = 0;
};

// Each row against its case's reference (the case's last row of the reference role that is ok,
// as in compare), the rows of a case anywhere among `rows`.
CaseJudgement judge_rows(const std::vector<ResultRow>& rows, const ToleranceOverrides& overrides,
                         std::vector<KnownFinding> registry);

}  // namespace arcverify

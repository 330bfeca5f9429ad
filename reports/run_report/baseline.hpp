#pragma once
// What changed since a previous report (its summary.json, from its directory or from a run in
// the history store, read as a Summary by verify/results): flags that appeared and vanished, and
// per method the accuracy and speed changes, judged by regression_thresholds.hpp.
#include <optional>
#include <string>

#include "arcverify/reports/report.hpp"
#include "arcverify/results/summary.hpp"

namespace arcverify::reports {

// Absent: no baseline was given.
using BaselineDiff = std::optional<Summary::BaselineChange>;

struct Baseline {
  bool present = false;
  Summary summary;     // the baseline's summary.json
  std::string source;  // "DIR" or "FILE run ID", as the report names it
};

// From --baseline DIR or --baseline-db FILE --baseline-run ID|latest; absent when neither is
// given. Throws InvalidInput for a missing or malformed summary, an unknown run or options that
// conflict.
Baseline load_baseline(const ReportOptions& options);

// `summary` is this report's; an absent baseline gives an absent diff.
BaselineDiff diff_baseline(const Baseline& baseline, const Summary& summary);

}  // namespace arcverify::reports

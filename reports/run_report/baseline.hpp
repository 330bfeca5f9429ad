#pragma once
// What changed since a previous report (its summary.json, from its directory or from a run in
// the history store): flags that appeared and vanished, and per method the accuracy and speed
// changes, judged by regression_thresholds.hpp.
#include <string>
#include <vector>

#include "arcverify/reports/report.hpp"
#include "arcverify/results/result_fields.hpp"

namespace arcverify::reports {

struct BaselineDiff {
  bool present = false;
  std::vector<Json> appeared, vanished;
  Json methods = Json::object();
};

struct Baseline {
  bool present = false;
  Json summary;        // the baseline's summary.json
  std::string source;  // "DIR" or "FILE run ID", as the report names it
};

// From --baseline DIR or --baseline-db FILE --baseline-run ID|latest; absent when neither is
// given. Throws InvalidInput for a missing summary, an unknown run or options that conflict.
Baseline load_baseline(const ReportOptions& options);

// `summary` is this report's summary.json; an absent baseline gives an absent diff.
BaselineDiff diff_baseline(const Baseline& baseline, const Json& summary);

}  // namespace arcverify::reports

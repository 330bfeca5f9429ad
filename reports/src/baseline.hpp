#pragma once
// What changed since a previous report (its summary.json): flags that appeared and vanished,
// and per method the accuracy and speed changes, judged by regression_thresholds.hpp.
#include <string>
#include <vector>

#include "arcverify/results/result_json.hpp"

namespace arcverify::reports {

struct BaselineDiff {
  bool present = false;
  std::vector<Json> appeared, vanished;
  Json methods = Json::object();
};

// `summary` is this report's summary.json; an empty `dir` gives an absent diff.
BaselineDiff diff_baseline(const std::string& dir, const Json& summary);

}  // namespace arcverify::reports

#pragma once
// The report's summary (the record and its JSON: arcverify/results/summary.hpp), made from a
// comparison: the verdict, per-method figures, every flag, the registry's matches, the
// tolerances in force and the manifest. The baseline diff and the documents read from it.
#include <string>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/summary.hpp"

namespace arcverify::reports {

// A flag as summary.json records it.
Summary::Flag flag_record(const Flag& flag);

// Without baseline and plots, which the report adds once it has them.
Summary summary_of(const Comparison& comparison, const Manifest& manifest,
                   const std::string& verdict, const ToleranceOverrides& overrides);

}  // namespace arcverify::reports

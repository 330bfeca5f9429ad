#pragma once
// summary.json: the verdict, per-method figures, every flag, the registry's matches, the
// tolerances in force and the manifest. The baseline diff and the documents read from it.
#include <string>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/result_json.hpp"

namespace arcverify::reports {

Json flag_json(const Flag& flag);

Json summary_json(const Comparison& comparison, const Json& manifest, const std::string& verdict,
                  const ToleranceOverrides& overrides);

}  // namespace arcverify::reports

#pragma once
// A verdict per external candidate (docs/design.md §6): what it said it is, and whether its results
// raised new flags, counted by kind. What a candidate said is shown as table text only.
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/manifest.hpp"

namespace arcverify::reports {

struct CandidateVerdict {
  std::string name;     // the method name (checked: letters, digits, _ . -)
  std::string says;     // its hello: "name version", untrusted text
  std::string command;  // as run
  long long results = 0, new_flags = 0;
  std::string verdict;  // "PASS: ..." or "FAIL: ..."
};

// In the manifest's order; empty when the run had no candidate.
std::vector<CandidateVerdict> candidate_verdicts(const Comparison& comparison,
                                                 const Manifest& manifest);

}  // namespace arcverify::reports

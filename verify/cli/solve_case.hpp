#pragma once
// One case through the chosen methods: what `arcverify solve` computes, as a function, so that
// the command (table or JSON) and the Python module (python/) share one code path and give the
// same numbers bit for bit.
#include <string>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify::cli {

struct SolveRequest {
  double n = 0;  // as given: checked to be an integer in [3, limits::n_max]
  double tf = 0;
  double phi = 0;
  double c = 0;
  std::string methods = "all";          // a comma-separated list, or all
  std::vector<std::string> options;     // method.key=value, as -o takes them
  std::vector<std::string> candidates;  // NAME=COMMAND, as --candidate takes them
  bool with_reference = false;          // the reference first when not named (solve --check)
};

struct SolvedCase {
  Problem problem;
  std::vector<MethodResult> results;  // in the order the methods were named, candidates last
};

// Throws InvalidInput (naming the value and what is allowed) for a case outside the domain, an
// unknown method, a bad option override, a method named that cannot take the case (naming its
// range; under "all" its result is invalid) or a candidate that cannot start or greet.
SolvedCase solve_case(const SolveRequest& request);

// solve_case as `arcverify solve --format json` prints it: {"case": ..., "results": [...]}.
Json solve_json(const SolveRequest& request);

}  // namespace arcverify::cli

#include "solve_case.hpp"

#include <algorithm>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/method_options.hpp"
#include "arcverify/methods/method_takes.hpp"

namespace arcverify::cli {

SolvedCase solve_case(const SolveRequest& request) {
  SolvedCase solved;
  Problem& problem = solved.problem;
  problem.n = checked_degree(request.n);
  problem.tf = request.tf;
  problem.phi = request.phi;
  problem.c = request.c;
  validate(problem);
  for (const auto& c : request.candidates) {
    const CandidateSpec spec = parse_candidate_argument(c);
    add_candidate(spec);
    greet_candidate(spec);
  }
  auto names = parse_method_list(request.methods);
  for (const auto& c : request.candidates) {
    const std::string name = c.substr(0, c.find('='));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  const std::string& reference = reference_method();
  if (request.with_reference && std::find(names.begin(), names.end(), reference) == names.end()) {
    names.insert(names.begin(), reference);
  }
  OptionOverrides overrides;
  for (const auto& o : request.options) add_override(overrides, o);
  // A method named that cannot take the case is refused; under "all" it is run, and its result
  // says invalid without solving, as in a sweep.
  if (request.methods != "all") {
    for (const auto& name : names) check_method_takes(*find_method(name), problem, overrides);
  }
  solved.results.reserve(names.size());
  for (const auto& name : names) {
    solved.results.push_back(run_method(*find_method(name), problem, overrides));
  }
  return solved;
}

Json solve_json(const SolveRequest& request) {
  const SolvedCase solved = solve_case(request);
  return solve_to_json(solved.problem, solved.results);
}

}  // namespace arcverify::cli

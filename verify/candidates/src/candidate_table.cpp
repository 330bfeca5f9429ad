// The table of declared candidates, each also a method of the catalogue.
#include "arcverify/candidates/candidate_table.hpp"

#include <vector>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify {
namespace {

// Specs live as long as the process: the catalogue's run functions refer to them by name.
std::vector<CandidateSpec>& candidates() {
  static std::vector<CandidateSpec> list;
  return list;
}

bool same(const CandidateSpec& a, const CandidateSpec& b) {
  return a.name == b.name && a.command == b.command && a.case_timeout_s == b.case_timeout_s &&
         a.hello_timeout_s == b.hello_timeout_s && a.env == b.env && a.cwd == b.cwd;
}

}  // namespace

bool is_candidate(const std::string& method) {
  return find_candidate(method) != nullptr;
}

const CandidateSpec* find_candidate(const std::string& method) {
  for (const auto& c : candidates())
    if (c.name == method) return &c;
  return nullptr;
}

void add_candidate(const CandidateSpec& spec) {
  check_candidate_name(spec.name);
  if (const CandidateSpec* known = find_candidate(spec.name)) {
    if (same(*known, spec)) return;
    throw InvalidInput("candidate '" + spec.name + "' is declared twice, differently");
  }
  if (find_method(spec.name))
    throw InvalidInput("candidate '" + spec.name +
                       "': the name of a built-in method; choose another");
  if (spec.command.empty()) throw InvalidInput("candidate '" + spec.name + "': empty command");
  if (!(spec.case_timeout_s > 0) || !(spec.hello_timeout_s > 0))
    throw InvalidInput("candidate '" + spec.name +
                       "': case_timeout_s and hello_timeout_s must be > 0");
  candidates().push_back(spec);
  const std::string name = spec.name;
  add_method(
      {name,
       "external candidate (docs/design.md §6): " + spec.command.front(),
       MethodRole::subject,
       tol::method::closed_form,
       {},
       [name](const Problem& p, const Options&) { return run_candidate(*find_candidate(name), p); },
       std::nullopt});
}

}  // namespace arcverify

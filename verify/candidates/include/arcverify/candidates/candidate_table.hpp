#pragma once
// The table of declared candidates (docs/design.md §6): every candidate this process was told of
// (a grid's [candidates], --candidate, a manifest being resumed or merged), each also a method of
// the catalogue (role subject, closed_form's tolerance) that runs it through
// candidate_session.hpp. Entries live as long as the process.
#include <string>

#include "arcverify/candidates/candidate_spec.hpp"

namespace arcverify {

// Adds the candidate to the table and the method catalogue; the same spec again is a no-op.
// Throws InvalidInput for a name the catalogue holds for something else, or a spec that cannot
// run (no command, a time limit not > 0).
void add_candidate(const CandidateSpec& spec);
bool is_candidate(const std::string& method);
const CandidateSpec* find_candidate(const std::string& method);

}  // namespace arcverify

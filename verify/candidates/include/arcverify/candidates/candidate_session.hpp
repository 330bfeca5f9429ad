#pragma once
// A candidate's conversation with this process (docs/design.md §6): started, greeted, asked one
// case at a time. What it prints is untrusted data: a crash, an exit, a hang past its case
// timeout, a line that is not a response or the wrong id costs that case only (status crashed,
// timeout or failed; the offending line quoted, cut to 200 characters; its last stderr lines),
// and it is restarted for the next case. One process per candidate and worker, run in a process
// group of its own: when it is stopped the whole group is ended, so that nothing it started
// outlives it.
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

// Starts the candidate, exchanges the hello, stops it: before a sweep, so that a candidate that
// cannot start or greet is refused (InvalidInput naming it, what it printed and its stderr).
CandidateHello greet_candidate(const CandidateSpec& spec);

// One case through the candidate's process in this process (started, or restarted after a
// failure, as needed). Never throws.
MethodResult run_candidate(const CandidateSpec& spec, const Problem& problem);

// Stops every candidate process this process started (stdin closed, a short grace, then its
// process group killed): for a process that leaves by _exit, past the static destructors that
// would otherwise do it.
void stop_candidates();

}  // namespace arcverify

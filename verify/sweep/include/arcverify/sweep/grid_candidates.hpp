#pragma once
// External candidates in grid files and manifests (docs/design.md §6):
//   [candidates.mine]
//   command = ["python3", "impl.py"]   # argv, no shell (or one string, split like a shell)
//   case_timeout_s = 10.0              # optional: per case [s]
//   hello_timeout_s = 30.0             # optional: to start and say hello [s]
//   env = { PYTHONHASHSEED = "0" }     # optional: added to the environment
//   cwd = "examples/candidates"        # optional: where it runs
// A grid file with [candidates] runs those commands, as a Makefile does.
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/results/manifest.hpp"
#include "arcverify/results/result_fields.hpp"

namespace arcverify {

// The manifest's record of a candidate (verify/results writes and reads it): its spec and what
// its hello said.
Manifest::RecordedCandidate candidate_record(const CandidateSpec& spec,
                                             const CandidateHello& hello);
// The spec a record declares; throws InvalidInput naming `where` for a name that cannot be one.
CandidateSpec candidate_from_record(const Manifest::RecordedCandidate& record,
                                    const std::string& where);

}  // namespace arcverify

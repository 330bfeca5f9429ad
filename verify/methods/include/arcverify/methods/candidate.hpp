#pragma once
// External candidates (DESIGN §8): any implementation of the closed form, in any language, as a
// long-lived process speaking JSON lines on stdin and stdout, protocol version 1:
//   arcverify -> {"hello": 1}                 candidate -> {"name": "...", "version": "..."}
//   arcverify -> {"id": "n4_tf5_phi1_c1", "n": 4, "tf": 5, "phi": 1, "c": 1}
//   candidate -> {"id": "...", "lambda1": ..., "lambda2": ...}  optional "s_max", "status"
//                ("ok" or "failed") and "message"
//   EOF on its stdin: it exits.
// A candidate is a method (role subject, closed_form's tolerance): arcverify judges its
// coefficients itself (certified max |a|/Phi, v(t_f), s_max recomputed; a claimed s_max that
// disagrees is a `claim` flag). What it prints is untrusted data: a crash, a hang past its case
// timeout, a line that is not a response or the wrong id costs that case only (status crashed,
// timeout or failed; the offending line quoted, cut to 200 characters; its last stderr lines),
// and it is restarted for the next case. One process per worker.
#include <string>
#include <utility>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct CandidateSpec {
  std::string name;                  // the method's name: letters, digits, _ . - (<= 64)
  std::vector<std::string> command;  // argv, run without a shell; argv[0] looked up on PATH
  double case_timeout_s = 10.0;      // per case [s]
  // For the start and the hello [s]: an interpreter or a JIT may take far longer to start than
  // to answer a case, and a loaded machine longer still.
  double hello_timeout_s = 30.0;
  std::vector<std::pair<std::string, std::string>> env;  // added to the environment
  std::string cwd;                                       // empty: the current directory
};

struct CandidateHello {
  std::string name, version;  // as it said: untrusted text
};

inline constexpr int candidate_protocol_version = 1;

// Throws InvalidInput naming the name and what is allowed.
void check_candidate_name(const std::string& name);
// Splits a command line as a POSIX shell would split words (quotes '...' and "...",
// backslash escapes), without expanding anything or starting a shell. Throws InvalidInput for
// an unterminated quote or an empty command.
std::vector<std::string> split_command(const std::string& text);
// NAME=COMMAND, as --candidate takes it.
CandidateSpec parse_candidate_argument(const std::string& argument);

// Starts the candidate, exchanges the hello, stops it: before a sweep, so that a candidate that
// cannot start or greet is refused (InvalidInput naming it, what it printed and its stderr).
CandidateHello greet_candidate(const CandidateSpec& spec);

// Adds the candidate to the method catalogue; the same spec again is a no-op. Throws
// InvalidInput for a name the catalogue holds for something else.
void add_candidate(const CandidateSpec& spec);
bool is_candidate(const std::string& method);
const CandidateSpec* find_candidate(const std::string& method);

// One case through the candidate's process in this process (started, or restarted after a
// failure, as needed). Never throws.
MethodResult run_candidate(const CandidateSpec& spec, const Problem& problem);

}  // namespace arcverify

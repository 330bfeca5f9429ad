#pragma once
// An external candidate as declared (docs/design.md §6): its name, the command that starts it,
// its time limits and where it runs. The protocol it speaks is candidate_protocol.hpp's; the table
// of declared candidates candidate_table.hpp's; its process and conversation
// candidate_session.hpp's.
#include <string>
#include <utility>
#include <vector>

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

// Throws InvalidInput naming the name and what is allowed.
void check_candidate_name(const std::string& name);
// Splits a command line as a POSIX shell would split words (quotes '...' and "...",
// backslash escapes), without expanding anything or starting a shell. Throws InvalidInput for
// an unterminated quote or an empty command.
std::vector<std::string> split_command(const std::string& text);
// NAME=COMMAND, as --candidate takes it.
CandidateSpec parse_candidate_argument(const std::string& argument);

}  // namespace arcverify

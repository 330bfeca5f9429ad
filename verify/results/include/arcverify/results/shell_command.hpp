#pragma once
// The words of a command the suite prints for a person to paste (a flag's `reproduce`, the
// command the --out policy suggests): each quoted for a POSIX shell, and the program named so
// that the command runs as printed from any directory (docs/design.md §4.6).
#include <string>

namespace arcverify {

// `word` as one word of a POSIX shell: as it is when it holds only safe characters, otherwise
// in single quotes (a quote inside as '\'').
std::string shell_word(const std::string& word);

// The absolute path of the running executable (/proc/self/exe), or empty when it cannot be read.
std::string running_executable();

// The first word of a printed command that runs `executable`: `arcverify` when the `arcverify`
// that `path` (a PATH value) finds is that same file, otherwise its absolute path, quoted.
// An empty `executable` gives `arcverify`.
std::string program_word(const std::string& executable, const std::string& path);

// program_word for this process and its PATH.
std::string this_program_word();

}  // namespace arcverify

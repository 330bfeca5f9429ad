#pragma once
// The directory a command writes into (--out): made if absent, refused if it cannot be one.
#include <string>

namespace arcverify {

// Creates `path` (and its parents) unless it is a directory already. Throws InvalidInput naming
// the path and the reason when it exists as something else or cannot be made (permissions, a
// parent that is a file): bad input, exit 2, before anything is computed.
void make_output_directory(const std::string& path);

}  // namespace arcverify

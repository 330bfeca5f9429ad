#pragma once
// SHA256SUMS in sha256sum's own format ("<64 hex digits>  <name>" a line, text mode), so that
// `sha256sum -c SHA256SUMS` checks a bundle as well as `arcverify reproduce` does.
#include <string>
#include <vector>

namespace arcverify::bundle {

// The SHA-256 of a file's bytes, in lower-case hex; throws InvalidInput naming the file when it
// cannot be read.
std::string sha256_of_file(const std::string& path);

// One line "DIGEST  NAME" for the file at `path`.
std::string sha256sum_line(const std::string& path, const std::string& name);

// Checks DIR/SHA256SUMS: every file it names is present and has its digest, and every other file
// under DIR is named (a file slipped in is as much a change as a file edited). Throws
// InvalidInput naming the first file that is missing, differs, or is not listed, or the line of
// SHA256SUMS that is not in the format.
void check_sha256sums(const std::string& dir);

}  // namespace arcverify::bundle

#pragma once
// The one reader of JSON-lines files (results.jsonl), with one error policy: a torn last line
// (no newline: a kill in the middle of a write) is the only tolerated defect; anything else is
// bad input naming the file and the line.
#include <cstdint>
#include <functional>
#include <string>

#include "arcverify/results/result_fields.hpp"

namespace arcverify {

struct JsonlScan {
  long long lines = 0;                // complete lines read
  std::uintmax_t complete_bytes = 0;  // length of the file up to the end of the last one
  bool torn_tail = false;             // bytes after it, without a newline
};

// Called for each complete line with its text (without the newline), its JSON and its 1-based
// number. An exception it throws becomes InvalidInput "PATH:LINE: not a result line: ...".
using JsonlLine = std::function<void(const std::string& text, const Json& json, long long line)>;

// Throws InvalidInput when the file cannot be read, or for any complete line that is empty, not
// JSON, or refused by on_line. A torn tail is not passed on: the scan says where it starts.
JsonlScan scan_jsonl(const std::string& path, const JsonlLine& on_line);

}  // namespace arcverify

#pragma once
// Files that are whole or absent: written to PATH.tmp, then renamed over PATH, so that a kill or
// a full disk never leaves half a manifest or half a report. Every write is checked.
#include <string>

#include "arcverify/results/result_fields.hpp"

namespace arcverify {

// Throws std::runtime_error naming the file when it cannot be written; removes PATH.tmp then.
void write_text_atomically(const std::string& path, const std::string& text);
void write_json_atomically(const std::string& path, const Json& j);

// Throws InvalidInput naming the file when it cannot be read or is not JSON.
Json read_json_file(const std::string& path);

}  // namespace arcverify

#pragma once
// Internal to the sweep: the (case, method) pairs already in results.jsonl, for --resume.
#include <cstdint>
#include <string>
#include <unordered_set>

namespace arcverify::detail {

// A 64-bit hash of (case id, method): 8 bytes a result, however long the ids. A collision could
// only skip a result, and merge's exact check would catch it.
std::uint64_t task_key(const std::string& case_id, const std::string& method);

struct DoneSet {
  std::unordered_set<std::uint64_t> keys;
  long long lines = 0;  // complete result lines in the file
};

// Reads results.jsonl by the one JSONL policy (results/jsonl.hpp) and cuts a torn last line off
// the file, so that appending goes on from a whole line. Any other defect is InvalidInput.
DoneSet load_done(const std::string& results_path);

}  // namespace arcverify::detail

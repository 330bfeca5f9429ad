#pragma once
// Combining the shards of a job array into one run.
#include <string>
#include <vector>

namespace arcverify {

struct MergeSummary {
  int shards = 0;
  long long lines = 0;
};

// Refuses (InvalidInput, with a clear message) mismatched grids, incomplete or repeated
// shards, missing shards, duplicate or missing results. Writes OUT/results.jsonl in expansion
// order and OUT/manifest.json.
MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace arcverify

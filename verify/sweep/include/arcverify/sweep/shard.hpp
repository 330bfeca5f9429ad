#pragma once
// A deterministic slice of a grid, so that the grid runs as a job array (docs/design.md §4.4).
#include <cstddef>
#include <functional>
#include <string>

#include "arcverify/results/manifest.hpp"  // limits::shards_max, which a manifest is checked by

namespace arcverify {

struct Shard {
  int k = 1;  // this slice, 1-based
  int n = 1;  // slices in all
};
// Parses "K/N" (1 <= K <= N <= limits::shards_max); throws InvalidInput naming the text.
Shard parse_shard(const std::string& text);
// Case i (0-based, in expansion order) belongs to slice (i mod N) + 1.
bool in_shard(std::size_t case_index, const Shard& shard);

// `--shard auto`: the shard a job engine's environment names, as "K/N" (docs/design.md §4.4):
//   Slurm job array (--array=1-N): K = SLURM_ARRAY_TASK_ID, N = SLURM_ARRAY_TASK_COUNT;
//   Kubernetes Indexed Job: K = JOB_COMPLETION_INDEX + 1 (it is 0-based), N = `shard_count`
//     (the Job's completions, which the pod's environment does not hold);
//   HTCondor: K = HTCONDOR_PROCESS + 1, the submit file passing $(Process) (0-based) so, and
//     N = `shard_count` (its `queue N`).
// `shard_count` 0: not given. Throws InvalidInput when no engine's variable is set, when two
// engines' are, when a count is missing, or when a value is not a count or index in range.
using Environment = std::function<const char*(const char*)>;
std::string shard_from_environment(int shard_count, const Environment& environment);

}  // namespace arcverify

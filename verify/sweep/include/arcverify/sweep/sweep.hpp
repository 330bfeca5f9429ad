#pragma once
// The sweep (docs/design.md §4.2): a grid's cases x methods, run by worker processes, streamed to
// DIR/results.jsonl one line per (case, method) as they finish, beside DIR/manifest.json.
#include <stdexcept>
#include <string>
#include <vector>

#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/shard.hpp"

namespace arcverify {

namespace limits {
inline constexpr int jobs_max = 256;  // worker processes of one sweep
}  // namespace limits

// The number of cores: the worker processes of a sweep (and a reproduction) unless told.
int default_jobs();
// Throws InvalidInput naming `jobs` unless it is in [1, limits::jobs_max]: the one check of
// --jobs, made by run_sweep and, before anything is touched, by the commands.
void check_jobs(int jobs);

struct SweepOptions {
  std::string out_dir;
  int jobs = default_jobs();  // worker processes, 1..limits::jobs_max
  Shard shard;
  bool resume = false;
  bool progress = true;  // progress on stderr (a bar on a terminal, plain lines otherwise)
  std::string command;   // the command line, for the manifest
};

struct SweepSummary {
  long long expected = 0;  // (case, method) pairs in this shard
  long long skipped = 0;   // already in results.jsonl (resume)
  long long written = 0;   // written by this run
  long long not_ok = 0;    // written with a status other than ok
  double wall_time_s = 0.0;
};

// SIGINT or SIGTERM stopped the sweep; what finished is on disk.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs the sweep; throws Interrupted when stopped by a signal, InvalidInput for bad input (existing
// results without --resume, a manifest from another grid) and std::runtime_error for internal
// failure.
SweepSummary run_sweep(const Grid& grid, const SweepOptions& options);

}  // namespace arcverify

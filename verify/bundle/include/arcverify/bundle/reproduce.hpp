#pragma once
// `arcverify reproduce`: a bundle (bundle.hpp) checked, re-run here and compared with what it
// records, result by result. The recorded grid (manifest.json, recorded_grid) is swept again
// with every recorded method, option, seed and candidate into DIR (the sweep's manifest.json
// and results.jsonl); the bundle's files go to DIR/recorded/. The two results files are then
// sorted on disk into the shard's case order in bounded memory and walked side by side, so a
// bundle of any size reproduces in the sweep's memory.
#include <map>
#include <string>
#include <vector>

#include "arcverify/bundle/environment.hpp"
#include "arcverify/sweep/shard.hpp"
#include "arcverify/sweep/sweep.hpp"

namespace arcverify::bundle {

struct ReproduceOptions {
  std::string archive;  // the bundle, a .tar.gz
  std::string out_dir;  // must not exist, unless `resume`
  // Complete the reproduction a stop left in out_dir (the sweep's --resume); a new one when
  // out_dir does not exist.
  bool resume = false;
  int jobs = default_jobs();  // the sweep's worker processes
  bool shard_given = false;
  Shard shard;  // with shard_given: this part of the recorded cases (a whole run only)
  bool progress = true;
  std::string command;  // the command line, for the sweep's manifest
};

// How one recorded (case, method) compares with its result here.
enum class Agreement {
  identical,         // every field but wall_time_s the same, numbers bit for bit
  within_tolerance,  // status, bound and options the same, each number within its tolerance
  differ,            // a number beyond its tolerance, or another status, bound or options
  missing,           // no result on one side (a candidate that cannot run here, a gap)
};
const char* to_string(Agreement agreement);

struct FieldDifference {
  std::string field;      // "s_max", "status", "iterations"
  std::string recorded;   // its text in the recorded line
  std::string now;        // and here
  std::string tolerance;  // the tolerance it was judged by ("s_max_rel = 1e-08"), or what
                          // decides ("must be equal", "not judged: an iteration count")
  bool beyond = false;    // this field makes the result differ
};

struct ResultDifference {
  std::string case_id, method;
  Agreement agreement = Agreement::differ;
  std::string tolerance;  // the method's tolerance, named
  std::vector<FieldDifference> fields;
};

struct AgreementCounts {
  long long identical = 0, within_tolerance = 0, differ = 0, missing = 0;
  void add(Agreement a);
};

namespace limits {
// Differences listed in reproduce.json/.md/.html, of each agreement; the rest are counted.
inline constexpr std::size_t reproduce_listed_max = 500;
}  // namespace limits

struct Reproduction {
  std::string archive, out_dir, recorded_dir;  // recorded_dir: the bundle's files, extracted
  std::string grid_source, grid_hash, recorded_host, recorded_end;
  Shard shard;
  AgreementCounts counts;
  std::map<std::string, AgreementCounts> per_method;  // in the grid's method order below
  std::vector<std::string> methods;
  std::vector<std::string> unavailable;  // "NAME: why" for each candidate that cannot run here
  std::vector<EnvironmentDifference> environment_differences;
  Json environment_here;
  // differ first, then missing, then within_tolerance, each in case order, each capped at
  // limits::reproduce_listed_max; `unlisted` counts the rest.
  std::vector<ResultDifference> differences;
  long long unlisted = 0;
  bool reproduced() const { return counts.differ == 0; }
};

// Throws InvalidInput (exit 2) before anything is run or left on disk: an existing DIR (without
// `resume`), a file that is not a bundle, a SHA256SUMS mismatch or a file missing (named), a
// --shard of a bundle that is itself a shard; with `resume`, a DIR holding another bundle's
// reproduction, or another shard's. Interrupted when the sweep is stopped by a signal.
Reproduction reproduce_bundle(const ReproduceOptions& options);

}  // namespace arcverify::bundle

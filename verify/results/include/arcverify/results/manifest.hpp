#pragma once
// DIR/manifest.json of a run, typed: what ran, with what, where and when (docs/design.md §4.3).
// One reader and one writer; the JSON is the one every version since the manifest's start
// wrote, key for key and in the same order, so old run directories still read and report.
// Reading is pure: the candidates a run declares stay records here, and the command that needs
// them in the catalogue registers them itself (register_run_candidates, verify/sweep).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/results/result_fields.hpp"

namespace arcverify {

namespace limits {
inline constexpr int shards_max = 1000000;  // slices of one grid (a job array's size)
}  // namespace limits

// Method -> its options, typed as the catalogue's (an integer, a number, a string), in the order
// written (the JSON keeps its keys' order); read back typed, so a resume or a report sets them
// again without a round-trip through "method.key=value" text.
using RecordedOptions = std::vector<std::pair<std::string, Options>>;
// The options recorded for `method`, or null.
const Options* recorded_for(const RecordedOptions& options, const std::string& method);

struct Manifest {
  struct RecordedGrid {
    std::string source;   // the grid file as given, or "default"
    std::string hash;     // of the expansion, methods, options, tolerances and candidates
    long long cases = 0;  // of the whole grid, every shard
    std::string text;     // the grid file's text: the run expands it again (recorded_grid)
  };
  struct RecordedShard {
    int k = 1;  // 1 <= k <= n <= limits::shards_max
    int n = 1;
  };
  struct ResultCount {
    long long lines = 0;     // in results.jsonl when the run ended
    long long expected = 0;  // (case, method) pairs of this shard
  };
  struct RecordedCandidate {  // one declared external candidate (docs/design.md §6)
    struct Hello {            // what it said when it started
      std::string name, version;
    };
    std::string name;
    std::vector<std::string> command;  // argv, run without a shell
    double case_timeout_s = 0.0;       // [s]
    // [s]; no writer records it (a run uses the candidate's default), a hand-made one may.
    std::optional<double> hello_timeout_s;
    std::vector<std::pair<std::string, std::string>> env;  // added to its environment
    std::string cwd;                                       // empty: the current directory
    std::optional<long long> protocol;                     // the protocol version it spoke
    std::optional<Hello> hello;
  };
  struct MergedShard {  // one shard of a merge
    std::string shard;  // "K/N"
    std::string dir, host, start;
    std::optional<std::string> end;  // UTC; null when that shard had not finished
  };

  std::string tool = "arcverify";
  // Library -> version, in the order written (arcverify, git_revision, the optimizers, ...).
  std::vector<std::pair<std::string, std::string>> versions;
  std::string command;  // the command line
  RecordedGrid grid;
  std::vector<std::string> methods;  // in the report's order
  RecordedOptions options;           // method -> its effective options
  RecordedOptions overrides;         // method -> only what --option or [options] changed
  double case_timeout_s = 60.0;      // per case and method [s]
  RecordedShard shard;
  int jobs = 1;                               // worker processes of the last (re)start
  std::string host;                           // where it ran
  std::string start;                          // UTC, ISO 8601 (2026-12-15T01:02:03Z)
  std::optional<std::string> end;             // UTC; null while running or when killed
  bool complete = false;                      // every (case, method) of the shard was written
  std::vector<std::string> resumed;           // UTC of each --resume
  std::vector<RecordedCandidate> candidates;  // in the grid's order
  std::optional<ResultCount> results;         // set when the run ended
  std::optional<std::vector<MergedShard>> merged_from;  // set by merge

  // The version of `library`, or "?" when the manifest has none.
  std::string version(const std::string& library) const;
};

// The manifest in `j`, checked for the shape every reader relies on (keys and their types, the
// shard k/n with 1 <= k <= n <= limits::shards_max): throws InvalidInput "WHERE: key 'PREFIXKEY'
// missing: must be ..." (or "of another type") for the first key that is wrong. A manifest is
// input: it may be edited, truncated or from elsewhere. `prefix` names where `j` sits in a
// bigger document ("manifest." inside summary.json).
Manifest manifest_from_json(const Json& j, const std::string& where,
                            const std::string& prefix = "");
// DIR/manifest.json by manifest_from_json; InvalidInput naming the file when it cannot be read
// or is not JSON.
Manifest read_manifest(const std::string& path);

Json manifest_json(const Manifest& manifest);
// `options` or `overrides` as the manifest writes them.
Json recorded_options_json(const RecordedOptions& options);
// One candidate's record as the manifest holds it (and the grid's hash covers it).
Json candidate_json(const Manifest::RecordedCandidate& candidate);
// The manifest as the report shows it: manifest_json without the methods' options and the grid's
// text, which the report shows apart.
Json manifest_shown_json(const Manifest& manifest);
// Atomically (atomic_file.hpp).
void write_manifest(const std::string& path, const Manifest& manifest);

}  // namespace arcverify

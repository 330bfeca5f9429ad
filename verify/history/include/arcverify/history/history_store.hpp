#pragma once
// The history of runs (docs/design.md §7): one SQLite file. What a run keeps: its manifest
// (revision, library versions, grid hash, host, times), per-method figures, flags by kind and by
// known finding, the verdict, and its whole summary.json (a later report's baseline).
//
// Safe for several writers: WAL journal, a busy timeout, and each run added in one
// BEGIN IMMEDIATE transaction, so two runs appending at once both land and a killed add leaves
// the store as it was.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arcverify/results/summary.hpp"

namespace arcverify::history {

class Database;

struct RunRecord {
  long long id = 0;
  std::string added_at;           // UTC, ISO 8601
  std::string run_dir;            // absolute
  std::string started, finished;  // UTC, ISO 8601, from the manifest
  std::string host, revision, arcverify_version, grid_hash, grid_source, command;
  long long cases = 0, results = 0;
  bool complete = false;
  std::string verdict;  // the report's verdict line
  long long new_flags = 0, known_flags = 0;
  std::map<std::string, std::string> versions;  // library -> version (manifest "versions")

  bool passed() const { return verdict.rfind("PASS", 0) == 0; }
};

struct MethodFigures {
  std::string method;
  long long results = 0, ok = 0;
  std::optional<double> worst_error, median_error;    // relative s_max error against certified
  std::optional<double> worst_violation;              // max |a|/Phi - 1
  std::optional<double> median_time_s, total_time_s;  // [s]
  long long new_flags = 0, known_flags = 0;
  std::optional<double> tolerance_s_max, tolerance_feasibility;
  // A hunt's row (add_hunt): the cases judged for the method and its best badness
  // (design.md §4.10); none on a sweep's.
  std::optional<long long> evaluations;
  std::optional<double> best_badness;
};

// What a hunt adds to its run beyond its summary (design.md §4.10): per method its evaluations
// and best badness, in the summary's order, and the whole hunt.json.
struct HuntFigures {
  struct Method {
    std::string method;
    long long evaluations = 0;
    double best_badness = 0;
  };
  std::vector<Method> methods;
  Json document;  // hunt.json as the hunt wrote it
};

struct FlagCount {
  std::string method, kind;
  std::string finding;      // the known finding; empty: a new flag
  bool over_bound = false;  // new: the finding matched it, past its bound
  long long count = 0;
};

struct FindingCount {
  std::string finding;
  long long matched = 0, allowed = -1, exceeded = 0;  // allowed -1: unbounded
};

struct RunDetail {
  RunRecord run;
  std::vector<MethodFigures> methods;  // in the report's order
  std::vector<FlagCount> flags;
  std::vector<FindingCount> findings;
  std::map<std::string, double> figures;  // the run's own figures (set_figure), by name
};

class HistoryStore {
 public:
  enum class Open {
    create,   // a new store where there is none (history add, run --history)
    existing  // refuse a path with no store (reading: report, list, show, a baseline)
  };
  // Opens PATH, migrating an older schema. Throws InvalidInput for a file that is not a store,
  // a store of a newer schema, or (Open::existing) no file.
  explicit HistoryStore(const std::string& path, Open mode = Open::existing);
  ~HistoryStore();
  HistoryStore(const HistoryStore&) = delete;
  HistoryStore& operator=(const HistoryStore&) = delete;

  struct Added {
    long long id = 0;
    bool already_present = false;  // the same run (directory and start time) was added before
  };
  // `summary` is the run's summary.json (its manifest inside; read_summary checked its shape);
  // `run_dir` is recorded. `inside_transaction`, when set, is called after the run's first row
  // is written and before the commit (the kill test).
  Added add_run(const Summary& summary, const std::string& run_dir,
                const std::function<void()>& inside_transaction = {});
  // A finished hunt as a run of its own series: `summary` as hunt_summary makes it (its grid
  // the hunt's series), `figures` its methods' evaluations and best badness and its hunt.json.
  Added add_hunt(const Summary& summary, const std::string& run_dir, const HuntFigures& figures);

  // Oldest first. An empty grid_hash: every grid; last > 0: only the last that many.
  std::vector<RunRecord> runs(const std::string& grid_hash = "", int last = 0);
  // Throws InvalidInput when there is no run ID.
  RunDetail detail(long long id);
  // The run's summary.json; throws InvalidInput when there is no run ID or it was stored
  // before the store kept summaries (schema 1).
  Json summary(long long id);
  // The id of the newest run; throws InvalidInput for an empty store.
  long long latest_id();
  // The id of the newest run that is not a hunt (a report's `--baseline-run latest`); throws
  // InvalidInput when there is none.
  long long latest_sweep_id();
  // The hunt.json of run ID; none for a sweep's run. Throws InvalidInput when there is no run ID.
  std::optional<Json> hunt(long long id);

  // Records (or replaces) a figure of run ID that is no method's, such as the mutation score
  // of its revision; the trend follows it (trend.hpp, run_figure_names()). Throws InvalidInput
  // when there is no run ID.
  void set_figure(long long id, const std::string& name, double value);

 private:
  Added add(const Summary& summary, const std::string& run_dir, const HuntFigures* hunt,
            const std::function<void()>& inside_transaction);
  std::unique_ptr<Database> db_;
};

}  // namespace arcverify::history

#pragma once
// Two stored runs of one series side by side (docs/design.md §7, `history compare`): the flags
// that appeared and disappeared, each method's figures with their change and whether the step
// rule calls it a step, the library-version and environment differences, and the verdict. It
// reads only the store (the runs' figures and their summary.json).
#include <optional>
#include <string>
#include <vector>

#include "arcverify/history/history_store.hpp"
#include "arcverify/history/trend.hpp"

namespace arcverify::history {

// Flags of one (method, kind, status) that one run has and the other has not.
struct FlagChange {
  std::string method, kind;
  std::string finding;  // the known finding; empty: a new flag
  long long count = 0;  // in the run that has them
  std::string case_id;  // one of its cases (the first in the summary), for a reproduce
  std::optional<std::string> reproduce;  // that case's reproduce command; none where no solve can
};

// One figure of one method (or of the run: method run_series_label) in A and in B.
struct FigureChange {
  std::string method;
  Figure figure = Figure::ok_rate;
  std::optional<double> a, b;  // nullopt: absent or not judged
  // The figure's step rule on the pair: |B - A| on its scale (trend.hpp) at least its smallest
  // step. A regression is a step that makes it worse.
  bool step = false, regression = false;
  // B against A on the figure's terms: B / A for a log-scale figure (errors, violations, time;
  // nullopt unless both are positive), B - A for a share (ok rate, mutation score).
  std::optional<double> change() const;
  // "x2.00" or "-25.00 pp"; "-" without a change.
  std::string change_text() const;
};

struct TextChange {
  std::string name, a, b;  // "-" where a side has none
};

struct RunComparison {
  RunRecord a, b;
  std::vector<FlagChange> appeared, disappeared;
  std::vector<FigureChange> figures;     // per method in B's order, then run figures
  std::vector<TextChange> versions;      // library versions (git_revision included) that differ
  std::vector<TextChange> environment;   // host, jobs, case timeout, command that differ
  std::vector<std::string> new_flags;    // "method kind": B's new flags that A had fewer of
  std::vector<std::string> regressions;  // "method figure": steps that make B worse
  bool worse() const { return !new_flags.empty() || !regressions.empty(); }
  std::string verdict() const;  // one line: COMPARE SAME / COMPARE OK / COMPARE WORSE
};

// Resolves a run as `history compare` takes it: an id, `latest` (the newest run), or
// `latest~N` (N runs of the newest run's grid before it). Throws InvalidInput naming the text.
long long resolve_run(HistoryStore& store, const std::string& text);

// Throws InvalidInput when either id is missing or the runs are of different grids.
RunComparison compare_runs(HistoryStore& store, long long a, long long b);
// The same from runs already read (the site compares many pairs of the runs it holds).
RunComparison compare_runs(const RunDetail& a, const Summary& summary_a, const RunDetail& b,
                           const Summary& summary_b);

// The comparison as `history compare --format json` prints it and the site's index.json holds.
Json comparison_json(const RunComparison& c);

}  // namespace arcverify::history

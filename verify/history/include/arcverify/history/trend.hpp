#pragma once
// The trend over stored runs of one grid (docs/design.md §7): per method and figure, the series
// across runs, its steps (step_detection.hpp) and whether each is a regression; and where library
// versions changed between runs.
#include <optional>
#include <string>
#include <vector>

#include "arcverify/history/history_store.hpp"

namespace arcverify::history {

// The figures a trend follows. Each is compared on its own scale (`transform`), so that a step
// means the same thing at every level: errors, violations and times change by factors. The
// method figures come with every run; a run figure only where one was recorded for the run
// (HistoryStore::set_figure): the mutation score, caught of killable mutants of scripts/mutate,
// which the nightly recipe measures weekly. Best badness only where a hunt recorded its run
// (HistoryStore::add_hunt): each method's worst case of the night's search (design.md §4.10).
enum class Figure {
  ok_rate,
  worst_error,
  worst_violation,
  median_time,
  mutation_score,
  best_badness
};

struct FigureRule {
  Figure figure;
  const char* name;   // as in tables and summary.json
  const char* label;  // axis label
  bool log_scale;     // steps on log10 of the value
  bool higher_is_worse;
  double min_step;  // smallest change called a step, on the (log) scale
  bool of_run;      // a run figure (one series, run_series_label), not one series per method
  bool of_hunt;     // a hunt's only: no series, row or plot where no run of it has a value
};

// The "method" of a run figure's series, in tables and in latest_regressions.
inline constexpr const char* run_series_label = "(run)";

// ok rate: half a percent of the method's cases (ok counts are deterministic for a revision;
// timeouts can flap by a case or two). Worst error and worst violation: a factor of 10, the
// baseline diff's error_ratio, and values below the method's tolerance / 100 are taken as that
// floor (a rise among 1e-16s is noise). Median time: a factor of 2, the baseline diff's
// time_ratio, on a shared machine whose nights differ by tens of percent; times below 100 µs
// count as 100 µs (timer and scheduler noise; the benchmarks measure the fast methods).
// Mutation score: half a percentage point (one mutant of up to 200), in either direction; it is
// deterministic for a revision, so any drop is a test lost or a mutant no longer caught.
// Best badness (log10 of size / tolerance, design.md §4.10): 1, a factor of 10 in the size as
// for the errors, higher worse, all alike below -2 (the errors' tolerance / 100); a badness is
// a logarithm already, so its scale is itself.
const std::vector<FigureRule>& figure_rules();

// The run figures' names, as `history figure --name` takes them.
std::vector<std::string> run_figure_names();

struct TrendStep {
  std::size_t run = 0;           // index into Trend::runs of the first run at the new level
  double before = 0, after = 0;  // the levels, in the figure's units (not its log)
  bool regression = false;
  bool tentative = false;  // started by the latest run: tomorrow confirms it
};

struct TrendSeries {
  std::string method;
  Figure figure = Figure::ok_rate;
  std::vector<std::optional<double>> values;  // per run; nullopt: absent or not judged
  std::vector<TrendStep> steps;
};

struct VersionChange {
  std::size_t run = 0;  // index of the first run with the new version
  std::string library, before, after;
};

struct Trend {
  std::string grid_hash;
  long long other_grid_runs = 0;  // stored runs of other grids, left out
  std::vector<RunRecord> runs;    // oldest first
  std::vector<std::string> methods;
  std::vector<TrendSeries> series;  // each method's figures, then each run figure recorded
  std::vector<VersionChange> version_changes;
  // Steps that the latest run starts and that make a figure worse: exit 1.
  std::vector<std::string> latest_regressions;
};

// grid_hash empty: the latest run's grid. last > 0: only the last that many runs of it.
// Throws InvalidInput when the store has no run (of that grid).
Trend build_trend(HistoryStore& store, const std::string& grid_hash, int last);

const FigureRule& rule_of(Figure f);

// What the step rule compares (a trend's series and `history compare`'s pair alike): a method's
// value of a method figure (nullopt: none to judge, as over no ok result), the floor below which
// its values are the same (errors and violations: the method's tolerance / 100; median time:
// 100 µs), and a value on the figure's scale (log10 of it at least the floor, where log_scale).
std::optional<double> figure_value(const MethodFigures& m, Figure f);
double floor_of(const MethodFigures& m, Figure f);
double to_scale(const FigureRule& rule, double v, double floor);
// The floor of a run figure's values (a share: rounding only).
double run_figure_floor();

}  // namespace arcverify::history

#pragma once
// OUT/summary.json of a report, typed: the verdict, per-method figures, every flag, the known
// findings' matches, the tolerances, the run's manifest (docs/design.md §4.3). Written by the
// report, read back by the history store and as a later report's baseline. One reader and one
// writer; the JSON is key for key the one earlier versions wrote.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/results/manifest.hpp"
#include "arcverify/results/result_fields.hpp"

namespace arcverify {

struct Summary {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();  // written as null

  struct MethodFigures {
    long long results = 0;
    long long ok = 0;
    double worst_error = nan;      // relative s_max error against the reference, over ok results
    double median_error = nan;     // the same, median
    double worst_violation = nan;  // max |a|/Phi - 1 over ok results; <= 0 is feasible
    double median_time_s = nan;    // [s]
    double total_time_s = 0.0;     // [s]
    long long new_flags = 0;
    long long known_flags = 0;
    long long proved = 0;                // the reference: results proved in ball arithmetic
    double tolerance_s_max = nan;        // relative
    double tolerance_feasibility = nan;  // on |a|/Phi - 1
  };
  struct Reproduce {
    std::optional<std::string> command;  // `solve ... --check`; none (null) where one solve cannot
  };
  struct Flag {
    std::string case_id;
    Problem problem;
    std::string method;
    std::string kind;
    std::string detail;
    double size = nan;  // the measured value the tolerance applies to
    double tolerance = nan;
    bool known = false;      // a known finding expects it
    std::string finding;     // that finding's id; empty: a new flag
    std::string over_bound;  // a finding matched it past its bound (then new); else empty
    // The shell command that re-runs its case and method and judges it (docs/design.md §4.6);
    // absent in summaries before 0.2.
    std::optional<Reproduce> reproduce;
  };
  struct Finding {  // a known finding of the registry and its matches in this run
    std::string id;
    std::string reason;
    long long matched = 0;
    std::string bound;       // as the registry states it ("at most 5", "unbounded")
    long long allowed = -1;  // -1: unbounded
    long long exceeded = 0;
    bool stale = false;  // matched nothing
  };
  struct MethodChange {  // one method's change since the baseline (docs/design.md §4.7)
    double median_time_ratio = nan;  // now / before; NaN when either is absent or before is 0
    double worst_error_ratio = nan;  // the same for the worst error
    double worst_error_before = nan;
    double worst_error_now = nan;
    long long ok_before = 0;
    long long ok_now = 0;
    bool speed_regression = false;     // by reports' regression thresholds
    bool accuracy_regression = false;  // likewise
  };
  struct BaselineChange {
    std::string source;                // the baseline: "DIR", or "FILE run ID" of a store
    std::vector<Flag> appeared_flags;  // in this report, not in the baseline
    std::vector<Flag> vanished_flags;  // in the baseline, not in this report
    std::vector<std::pair<std::string, MethodChange>> methods;  // this report's, the baseline's too
  };
  struct TriageGroup {  // one group of new flags, bisected along kappa (docs/design.md §4.6)
    std::string method, kind;
    long long n = 0;
    double tf = nan;            // [s]
    double c = nan;             // [m]
    std::vector<double> edges;  // kappa where the verdict changes, ascending
    long long solves = 0;       // probes the group needed
    std::string note;           // why it was cut or not bisected; empty when every edge was found
  };
  struct TriageLimits {    // the triage's bounds and what they cut
    long long groups = 0;  // groups bisected at most
    long long solves_per_edge = 0;
    long long edges_per_group = 0;
    double edge_rel = nan;        // an edge's bracket, relative to kappa
    double solve_budget_s = nan;  // [s]
    double total_budget_s = nan;  // [s]
    bool budget_spent = false;    // the overall budget cut it
    long long groups_found = 0;
    long long not_bisectable_flags = 0;
  };
  // The tolerances the comparison used, as verify/compare's table of checks gives them.
  struct Tolerances {
    struct PerMethod {
      double s_max_rel = nan;    // relative
      double feasibility = nan;  // on |a|/Phi - 1
    };
    std::vector<std::pair<std::string, PerMethod>> methods;
    std::vector<std::pair<std::string, double>> constants;  // every named constant, by its key
    // Each check and the keys of the tolerances it is judged by; absent in summaries before 0.2.
    std::optional<std::vector<std::pair<std::string, std::vector<std::string>>>> checks;
  };
  struct Plots {
    long long written = 0;
    std::string problem;  // why some are missing; empty when all were drawn
  };

  std::string verdict;  // one line: PASS: / FAIL: / INCOMPLETE: ...
  long long new_flags = 0;
  long long known_flags = 0;
  long long results = 0;                                       // compared rows
  std::vector<std::pair<std::string, MethodFigures>> methods;  // in the report's order
  std::vector<Flag> flags;
  std::vector<Finding> registry;
  Tolerances tolerances;
  Manifest manifest;
  // The triage of the new flags and its limits (docs/design.md §4.6); absent before 0.2.
  std::optional<std::vector<TriageGroup>> triage;
  std::optional<TriageLimits> triage_limits;
  // The change since a baseline; absent (or null on disk): the report had no baseline.
  std::optional<BaselineChange> baseline;
  std::optional<Plots> plots;
};

// The summary in `j`: throws InvalidInput "WHERE: key 'KEY' missing: must be ..." (or "of
// another type") for the first key that is wrong, the manifest inside checked as
// manifest_from_json checks one ("manifest.grid.hash").
Summary summary_from_json(const Json& j, const std::string& where);
// OUT/summary.json by summary_from_json; InvalidInput naming the file when it cannot be read
// or is not JSON.
Summary read_summary(const std::string& path);

Json summary_json(const Summary& summary);
// summary.json's "tolerances" as verify/compare's tolerances_json makes it, read as the summary
// reads it: InvalidInput naming `where` and the first bad key.
Summary::Tolerances tolerances_from_json(const Json& j, const std::string& where);
// One method's figures as summary.json's "methods" holds them (the writer's own keys).
Json figures_json(const Summary::MethodFigures& figures);
// Atomically (atomic_file.hpp).
void write_summary(const std::string& path, const Summary& summary);

}  // namespace arcverify

#pragma once
// The comparison (DESIGN §4): every (case, method) against the certified reference of its case,
// each check with a named tolerance; a broken check is a flag; a registry of known findings
// (the paper's errata, known solver weaknesses) marks the flags it expects.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"
#include "arcverify/verify/grid.hpp"

namespace arcverify {

struct ResultRow {
  std::string case_id;
  Problem problem;
  MethodResult result;
};

// Reads results.jsonl; throws InvalidInput naming the file and line of a bad line.
std::vector<ResultRow> read_results(const std::string& path);

struct Flag {
  std::string case_id;
  Problem problem;
  std::string method;
  std::string kind;    // status, s_max_error, lambda1_error, lambda2_error, infeasible,
                       // end_velocity, active_bound, consistency, reference, erratum
  std::string detail;  // erratum id, status text, ...
  double size = 0.0;   // the measured value the tolerance applies to
  double tolerance = 0.0;
  std::string known_id;  // the registry entry that expects it; empty: a new flag
  std::string known_reason;
  bool known() const { return !known_id.empty(); }
};

// Per (case, method): the errors against certified (NaN where undefined).
struct RowErrors {
  double s_max_rel = 0.0;
  double lambda1_rel = 0.0;
  double lambda2_rel = 0.0;
  double violation = 0.0;         // certified max |a|/phi - 1
  double end_velocity_rel = 0.0;  // |v(t_f)| t_f / |s_max(certified)|
  int flags = 0;
  int new_flags = 0;
};

struct MethodSummary {
  long long results = 0;
  long long ok = 0;
  double worst_error = 0.0;  // s_max, relative, over ok results
  double median_error = 0.0;
  double worst_violation = -INFINITY;  // over ok results; <= 0 is feasible
  double median_time_s = 0.0;
  double total_time_s = 0.0;
  long long new_flags = 0;
  long long known_flags = 0;
  double tolerance_s_max = 0.0;
  double tolerance_feasibility = 0.0;
};

struct KnownFinding {
  std::string id;
  std::string reason;
  // What it matches; empty strings match anything.
  std::string method;
  std::string kind;
  std::string detail;           // exact
  std::string detail_contains;  // substring
  long long matched = 0;        // flags it matched in this comparison
};

// The registry file (TOML, [[finding]] tables); throws InvalidInput naming file, line, key.
std::vector<KnownFinding> load_registry(const std::string& path);

// Named tolerances of the checks that are the same for every method.
namespace check_tol {
inline constexpr double end_velocity_rel = 1e-9;    // |v(t_f)| t_f / s_max
inline constexpr double consistency_exact = 1e-12;  // equal (n, kappa), exact methods
}  // namespace check_tol

struct Comparison {
  std::vector<ResultRow> rows;
  std::vector<RowErrors> errors;  // parallel to rows
  std::vector<Flag> flags;
  std::map<std::string, MethodSummary> methods;
  std::vector<std::string> method_order;
  std::vector<KnownFinding> registry;  // with match counts
  long long new_flags = 0;
  long long known_flags = 0;
};

// Tolerances per method: tolerances.hpp, overridden by the grid's [tolerances].
struct Tolerances {
  double s_max_rel = 0.0;
  double feasibility = 0.0;
};
Tolerances tolerances_for(const std::string& method,
                          const std::map<std::string, ToleranceOverride>& overrides);

Comparison compare(std::vector<ResultRow> rows,
                   const std::map<std::string, ToleranceOverride>& overrides,
                   std::vector<KnownFinding> registry);

}  // namespace arcverify

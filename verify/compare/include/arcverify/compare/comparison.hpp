#pragma once
// The comparison (DESIGN §4): every (case, method) against the reference of its case, each check
// with a named tolerance; a broken check is a flag; the registry of known findings marks the
// flags it expects.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "arcverify/compare/known_findings.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct Flag {
  std::string case_id;
  Problem problem;
  std::string method;
  std::string kind;    // status, s_max_error, lambda1_error, lambda2_error, infeasible,
                       // end_velocity, active_bound, consistency, reference, unproved, erratum
  std::string detail;  // erratum id, status text, ...
  double size = 0.0;   // the measured value the tolerance applies to
  double tolerance = 0.0;
  std::string known_id;  // the registry entry that expects it; empty: a new flag
  std::string known_reason;
  std::string over_bound;  // a finding matched it, but past that finding's bound: new
  bool known() const { return !known_id.empty(); }
};

// Per (case, method): the errors against the reference (NaN where undefined).
struct RowErrors {
  double s_max_rel = 0.0;
  double lambda1_rel = 0.0;
  double lambda2_rel = 0.0;
  double violation = 0.0;         // certified max |a|/phi - 1
  double end_velocity_rel = 0.0;  // |v(t_f)| t_f / |s_max(reference)|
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
  long long proved = 0;  // the reference: results whose interval is proved in ball arithmetic
};

struct Comparison {
  std::vector<ResultRow> rows;
  std::vector<RowErrors> errors;  // parallel to rows
  std::vector<Flag> flags;
  std::map<std::string, MethodSummary> methods;
  std::vector<std::string> method_order;  // the catalogue's order
  std::vector<KnownFinding> registry;     // with match counts
  long long new_flags = 0;
  long long known_flags = 0;
};

Comparison compare(std::vector<ResultRow> rows, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry);

}  // namespace arcverify

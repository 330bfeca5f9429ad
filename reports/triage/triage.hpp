#pragma once
// Triage (docs/design.md §4.6): for each group of new flags (method, kind, n, with t_f and c
// fixed) the edges along kappa where the verdict changes, found by bisection between the
// neighbouring grid points, re-running the method (in this process; a candidate through its
// process) and judging each probe with the report's comparison on that one case.
#include <functional>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/results/summary.hpp"
#include "document.hpp"
#include "flag_reproduce_command.hpp"

namespace arcverify::reports {

namespace triage_limit {
inline constexpr std::size_t groups = 20;          // groups bisected; the rest are counted
inline constexpr int solves_per_edge = 40;         // probes (each the method and its reference)
inline constexpr std::size_t edges_per_group = 8;  // verdict changes bisected in one group
// An edge is given when the bracket around it is this narrow, relative to its lower end.
inline constexpr double edge_rel = 1e-6;
// A probe past this ends the bisection of its method (every group of it) [s].
inline constexpr double solve_budget_s = 10.0;
// No probe starts once the triage has run this long [s].
inline constexpr double total_budget_s = 120.0;
}  // namespace triage_limit

// The triage's time. A probe (the method and its reference on one case) runs to its end: in the
// report's process it cannot be stopped safely. So the budgets act between probes: none starts
// once `total_s` has passed since the triage began, and one that took longer than `solve_s`
// ends the bisection of its method.
struct TriageBudget {
  double solve_s = triage_limit::solve_budget_s;
  double total_s = triage_limit::total_budget_s;
};

class ProbeClock {
 public:
  using Now = std::function<double()>;  // seconds, monotonic
  explicit ProbeClock(TriageBudget budget, Now now = steady_seconds);
  // Another probe may start: less than total_s since construction.
  bool may_start() const { return now_() - start_ < budget_.total_s; }
  // Runs the probe; its seconds.
  double time(const std::function<void()>& probe) const;
  // A probe of these seconds is past the per-solve budget.
  bool past_solve_budget(double seconds) const { return seconds > budget_.solve_s; }
  const TriageBudget& budget() const { return budget_; }
  double elapsed() const { return now_() - start_; }

  static double steady_seconds();

 private:
  TriageBudget budget_;
  Now now_;
  double start_ = 0.0;
};

struct TriageGroup {
  std::string method, kind;
  int n = 0;
  double tf = 0.0, c = 0.0;
  std::vector<double> edges;  // kappa, ascending; each within edge_rel unless `note` says not
  int solves = 0;
  std::string note;  // why it was cut or not bisected; empty when every edge was found
};

struct Triage {
  std::vector<TriageGroup> groups;
  std::size_t groups_found = 0;    // groups of new flags, bisected or not (past the limit)
  std::size_t not_bisectable = 0;  // new flags of a check across cases (consistency)
  TriageBudget budget;
  bool budget_spent = false;  // the overall budget cut it
  double elapsed_s = 0.0;     // the triage's time (not written when no group is bisected)
};

// `registry_path`: the registry the comparison used, loaded again for each probe.
Triage run_triage(const Comparison& comparison, const ReproduceContext& context,
                  const std::string& registry_path, const ProbeClock& clock = ProbeClock({}));

// summary.json: every flag's `reproduce` (null for a kind no single case raises) and `triage`.
void add_reproduce_and_triage(Summary& summary, const Comparison& comparison,
                              const ReproduceContext& context, const Triage& triage);

// The report's "Triage" section.
void triage_section(Document& doc, const Triage& triage);

}  // namespace arcverify::reports

#include "triage.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"

namespace arcverify::reports {
namespace {

// A method's line along kappa: n, t_f and c fixed.
struct Line {
  std::string method;
  int n = 0;
  double tf = 0.0, c = 0.0;
  bool operator<(const Line& o) const {
    return std::tie(method, n, tf, c) < std::tie(o.method, o.n, o.tf, o.c);
  }
};

struct Group {
  Line line;
  std::string kind;
  bool operator<(const Group& o) const { return std::tie(line, kind) < std::tie(o.line, o.kind); }
};

// What the run has on a line: its grid points, and whether the method crashed or hung there
// (re-running it in the report's process could take the report down or never return).
struct LinePoints {
  std::set<double> kappas;
  bool unsafe = false;
};

// Re-runs a method at a point of its line and judges it; each point once, within the budget.
class Prober {
 public:
  Prober(const ReproduceContext& context, std::vector<KnownFinding> registry,
         const ProbeClock& clock)
      : context_(context), registry_(std::move(registry)), clock_(clock) {}

  // The kinds of the method's new flags at kappa on its line; null when the probe may not run
  // (the overall budget spent, or a probe of the method past the per-solve budget).
  const std::set<std::string>* new_kinds(const Line& line, double kappa) {
    const auto key = std::make_tuple(line.method, line.n, line.tf, line.c, kappa);
    if (const auto it = cache_.find(key); it != cache_.end()) return &it->second;
    if (!refuse(line.method).empty()) return nullptr;
    std::set<std::string> kinds;
    const double seconds = clock_.time([&] { kinds = probe(line, kappa); });
    if (clock_.past_solve_budget(seconds)) slow_[line.method] = seconds;
    return &(cache_[key] = std::move(kinds));
  }

  // Why no more probes of the method run, or empty.
  std::string cut(const std::string& method) const {
    if (const auto it = slow_.find(method); it != slow_.end()) {
      return fmt::format("cut: a probe took {:.3g} s, past the per-solve budget of {:g} s",
                         it->second, clock_.budget().solve_s);
    }
    if (!clock_.may_start()) {
      return fmt::format("cut: the triage's budget of {:g} s ran out", clock_.budget().total_s);
    }
    return "";
  }

  // cut(method), at a probe or a group that it stops: a budget is only said to be spent where
  // it refused something, not when it ran out after the last probe.
  std::string refuse(const std::string& method) {
    std::string why = cut(method);
    if (!why.empty() && !clock_.may_start()) spent_ = true;
    return why;
  }
  bool budget_spent() const { return spent_; }

 private:
  std::set<std::string> probe(const Line& line, double kappa) {
    Problem p;
    p.n = line.n, p.tf = line.tf, p.c = line.c;
    p.phi = kappa * line.c / (line.tf * line.tf);
    std::vector<std::string> methods{reference_method()};
    for (const auto& m : methods_for(line.method, context_)) {
      if (m != reference_method()) methods.push_back(m);
    }
    std::vector<ResultRow> rows;
    for (const auto& m : methods) {
      rows.push_back({case_id(p), p, run_method(*find_method(m), p, context_.options)});
    }
    std::set<std::string> kinds;
    for (const auto& f : compare(rows, context_.tolerances, registry_).flags) {
      if (f.method == line.method && !f.known()) kinds.insert(std::string(check_name(f.kind)));
    }
    return kinds;
  }

 public:
  // Why the method cannot be re-run here (a candidate that does not start), or empty.
  std::string unavailable(const std::string& method) {
    const CandidateSpec* spec = find_candidate(method);
    if (!spec) return "";
    const auto it = greeted_.find(method);
    if (it != greeted_.end()) return it->second;
    std::string why;
    try {
      greet_candidate(*spec);
    } catch (const std::exception& e) {
      why = std::string("not re-run: ") + e.what();
    }
    return greeted_[method] = why;
  }

 private:
  const ReproduceContext& context_;
  std::vector<KnownFinding> registry_;
  const ProbeClock& clock_;
  std::map<std::string, double> slow_;  // method -> seconds of its probe past the budget
  bool spent_ = false;                  // a probe or a group refused for the overall budget
  std::map<std::tuple<std::string, int, double, double, double>, std::set<std::string>> cache_;
  std::map<std::string, std::string> greeted_;
};

// The edge between lo (verdict `at_lo`) and hi, to triage_limit::edge_rel unless the probes
// run out or may not run (then `converged` is false): the middle of the last bracket.
double bisect(double lo, double hi, bool at_lo,
              const std::function<std::optional<bool>(double)>& flagged, int& solves,
              bool& converged) {
  for (int used = 0; hi - lo > triage_limit::edge_rel * lo && used < triage_limit::solves_per_edge;
       ++used) {
    // Geometric while the bracket spans more than a factor of 4 (a logspace grid), then halves.
    const double mid = hi > 4 * lo ? std::sqrt(lo * hi) : lo + (hi - lo) / 2;
    const std::optional<bool> verdict = flagged(mid);
    if (!verdict) break;
    ++solves;
    (*verdict == at_lo ? lo : hi) = mid;
  }
  converged = hi - lo <= triage_limit::edge_rel * lo;
  return lo + (hi - lo) / 2;
}

TriageGroup triage_group(const Group& g, const std::set<double>& flagged_at,
                         const LinePoints& points, Prober& prober) {
  TriageGroup out{g.line.method, g.kind, g.line.n, g.line.tf, g.line.c, {}, 0, ""};
  if (points.unsafe) {
    out.note = "not re-run: the method crashed or hung on this line in the sweep";
    return out;
  }
  out.note = prober.unavailable(g.line.method);
  if (out.note.empty()) out.note = prober.refuse(g.line.method);
  if (!out.note.empty()) return out;
  bool refused = false;  // a probe of this group did not run: its note says why
  const auto flagged = [&](double kappa) -> std::optional<bool> {
    const std::set<std::string>* kinds = prober.new_kinds(g.line, kappa);
    refused |= kinds == nullptr;
    if (kinds == nullptr) return std::nullopt;
    return kinds->count(g.kind) > 0;
  };
  const std::vector<double> kappas(points.kappas.begin(), points.kappas.end());
  int unconverged = 0;
  for (std::size_t i = 1; i < kappas.size(); ++i) {
    const bool at_lo = flagged_at.count(kappas[i - 1]) > 0;
    if (at_lo == (flagged_at.count(kappas[i]) > 0)) continue;
    if (out.edges.size() == triage_limit::edges_per_group) {
      out.note =
          fmt::format("cut: only the first {} edges bisected", triage_limit::edges_per_group);
      break;
    }
    if (!prober.refuse(g.line.method).empty()) {
      refused = true;  // an edge left unbisected
      break;
    }
    bool converged = false;
    out.edges.push_back(bisect(kappas[i - 1], kappas[i], at_lo, flagged, out.solves, converged));
    unconverged += !converged;
  }
  if (const std::string cut = prober.cut(g.line.method); refused && out.note.empty()) {
    out.note = cut;  // the edges given so far, each within edge_rel unless it is the last
  } else if (unconverged > 0 && out.note.empty()) {
    out.note = fmt::format("cut: {} edges not within {:g} after {} solves", unconverged,
                           triage_limit::edge_rel, triage_limit::solves_per_edge);
  }
  return out;
}

}  // namespace

Triage run_triage(const Comparison& cmp, const ReproduceContext& context,
                  const std::string& registry_path, const ProbeClock& clock) {
  Triage out;
  out.budget = clock.budget();
  std::map<Group, std::set<double>> groups;  // the kappas of its new flags
  for (const auto& f : cmp.flags) {
    // A result the sweep never wrote is for --resume, not for bisection.
    if (f.known() || f.detail.rfind(std::string(to_string(Status::missing)) + ":", 0) == 0)
      continue;
    if (reproduce_command(f, context).empty()) {
      ++out.not_bisectable;
      continue;
    }
    groups[{{f.method, f.problem.n, f.problem.tf, f.problem.c}, std::string(check_name(f.kind))}]
        .insert(kappa(f.problem));
  }
  out.groups_found = groups.size();
  while (groups.size() > triage_limit::groups) groups.erase(std::prev(groups.end()));
  if (groups.empty()) return out;
  std::map<Line, LinePoints> lines;
  for (const auto& [g, _] : groups) lines[g.line];
  for (const auto& row : cmp.rows) {
    const auto it = lines.find({row.result.method, row.problem.n, row.problem.tf, row.problem.c});
    const Status s = row.result.status;
    if (it == lines.end() || s == Status::missing) continue;
    it->second.kappas.insert(kappa(row.problem));
    it->second.unsafe |=
        (s == Status::crashed || s == Status::timeout) && !is_candidate(row.result.method);
  }
  Prober prober(context, load_registry(registry_path), clock);
  for (const auto& [g, flagged_at] : groups) {
    out.groups.push_back(triage_group(g, flagged_at, lines.at(g.line), prober));
  }
  out.budget_spent = prober.budget_spent();
  out.elapsed_s = clock.elapsed();
  return out;
}

ProbeClock::ProbeClock(TriageBudget budget, Now now)
    : budget_(budget), now_(std::move(now)), start_(now_()) {}

double ProbeClock::time(const std::function<void()>& probe) const {
  const double begin = now_();
  probe();
  return now_() - begin;
}

double ProbeClock::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void add_reproduce_and_triage(Summary& summary, const Comparison& cmp,
                              const ReproduceContext& context, const Triage& triage) {
  auto& flags = summary.flags;
  for (std::size_t i = 0; i < cmp.flags.size() && i < flags.size(); ++i) {
    const std::string command = reproduce_command(cmp.flags[i], context);
    flags[i].reproduce =
        Summary::Reproduce{command.empty() ? std::nullopt : std::optional(command)};
  }
  std::vector<Summary::TriageGroup> groups;
  for (const auto& g : triage.groups) {
    groups.push_back({g.method, g.kind, g.n, g.tf, g.c, g.edges, g.solves, g.note});
  }
  summary.triage = groups;
  summary.triage_limits =
      Summary::TriageLimits{static_cast<long long>(triage_limit::groups),
                            triage_limit::solves_per_edge,
                            static_cast<long long>(triage_limit::edges_per_group),
                            triage_limit::edge_rel,
                            triage.budget.solve_s,
                            triage.budget.total_s,
                            triage.budget_spent,
                            static_cast<long long>(triage.groups_found),
                            static_cast<long long>(triage.not_bisectable)};
}

void triage_section(Document& doc, const Triage& triage) {
  doc.heading("Triage");
  doc.paragraph(fmt::format(
      "For each group of new flags (method, kind, n; t_f and c fixed), where along kappa the "
      "verdict changes: bisected between the neighbouring grid points, re-running the method, "
      "to {:g} relative (at most {} solves an edge, {} edges a group; no probe starts after "
      "{:g} s of triage, and a probe past {:g} s ends its method's bisection). Each flag's "
      "`reproduce` command (summary.json, results.csv) re-runs its case and method and judges it.",
      triage_limit::edge_rel, triage_limit::solves_per_edge, triage_limit::edges_per_group,
      triage.budget.total_s, triage.budget.solve_s));
  if (triage.budget_spent) {
    doc.paragraph(
        fmt::format("**Cut:** the triage's budget of {:g} s ran out; the groups it "
                    "did not finish say so.",
                    triage.budget.total_s));
  }
  if (triage.groups_found > triage.groups.size()) {
    doc.paragraph(fmt::format("**Cut:** {} groups of new flags; the first {} are bisected.",
                              triage.groups_found, triage.groups.size()));
  }
  if (triage.not_bisectable > 0) {
    doc.paragraph(fmt::format(
        "{} new flags compare cases with each other (consistency): no single case reproduces "
        "them, so they have no `reproduce` command and are not bisected.",
        triage.not_bisectable));
  }
  if (triage.groups.empty()) {
    doc.paragraph("No group of new flags to bisect.");
    return;
  }
  Table t{{"method", "kind", "n", "t_f", "c", "edges (kappa)", "solves", "note"}, {}};
  for (const auto& g : triage.groups) {
    std::string edges;
    for (double e : g.edges) edges += (edges.empty() ? "" : ", ") + fmt::format("{:.9g}", e);
    t.rows.push_back({g.method, g.kind, std::to_string(g.n), fmt::format("{}", g.tf),
                      fmt::format("{}", g.c), edges.empty() ? "none between grid points" : edges,
                      std::to_string(g.solves), g.note});
  }
  doc.table(std::move(t));
}

}  // namespace arcverify::reports

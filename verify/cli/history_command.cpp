// `arcverify history add|figure|report|list|show` (compare, publish: files of their own): the store
// of past runs (docs/design.md §7).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "arcverify/history/history_store.hpp"
#include "arcverify/history/trend.hpp"
#include "arcverify/reports/trend_report.hpp"
#include "arcverify/results/summary.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct HistoryArgs {
  std::string db, run_dir, out, grid_hash;
  int last = 0;
  long long run = 0;
  std::string figure_run = "latest", figure_name;
  double figure_value = NAN;
  OutFlags out_flags;  // history report's --force
};

void check_last(int last) {
  if (last < 0)
    throw InvalidInput("--last " + std::to_string(last) + ": must be a positive count (0: all)");
}

std::string figure(const std::optional<double>& v) {
  return v ? fmt::format("{:.3g}", *v) : "-";
}

int list_runs(const HistoryArgs& a) {
  check_last(a.last);
  history::HistoryStore store(a.db);
  fmt::print("{:>5}  {:20}  {:12}  {:16}  {:>7}  {:>9}  {}\n", "run", "started", "revision", "grid",
             "cases", "new flags", "verdict");
  for (const auto& r : store.runs(a.grid_hash, a.last)) {
    fmt::print("{:>5}  {:20}  {:12}  {:16}  {:>7}  {:>9}  {}\n", r.id, r.started, r.revision,
               r.grid_hash, r.cases, r.new_flags, r.verdict.substr(0, r.verdict.find(':')));
  }
  return exit_code::ok;
}

int show_run(const HistoryArgs& a) {
  history::HistoryStore store(a.db);
  const auto d = store.detail(a.run);
  const auto& r = d.run;
  fmt::print(
      "run {}: {}\n  started {}, finished {}, host {}, added {}\n  revision {} "
      "(arcverify {}), grid {} ({}, {} cases, {} results{})\n  directory {}\n  command {}\n",
      r.id, r.verdict, r.started, r.finished, r.host, r.added_at, r.revision, r.arcverify_version,
      r.grid_hash, r.grid_source, r.cases, r.results, r.complete ? "" : ", incomplete", r.run_dir,
      r.command);
  fmt::print("  versions:");
  for (const auto& [library, version] : r.versions) fmt::print(" {} {};", library, version);
  fmt::print("\n\n{:22} {:>7} {:>7} {:>11} {:>11} {:>11} {:>11} {:>6} {:>6}\n", "method", "results",
             "ok", "worst err", "median err", "worst viol", "median s", "new", "known");
  for (const auto& m : d.methods) {
    fmt::print("{:22} {:>7} {:>7} {:>11} {:>11} {:>11} {:>11} {:>6} {:>6}\n", m.method, m.results,
               m.ok, figure(m.worst_error), figure(m.median_error), figure(m.worst_violation),
               figure(m.median_time_s), m.new_flags, m.known_flags);
  }
  fmt::print("\nflags by kind:\n");
  for (const auto& f : d.flags) {
    fmt::print("  {:22} {:24} {:6} {}{}\n", f.method, f.kind, f.count,
               f.finding.empty() ? "new" : "known: " + f.finding,
               f.over_bound ? " (over bound)" : "");
  }
  fmt::print("known findings:\n");
  for (const auto& k : d.findings) {
    fmt::print("  {:36} matched {:6} allowed {:>9} exceeded {}\n", k.finding, k.matched,
               k.allowed < 0 ? std::string("unbounded") : std::to_string(k.allowed), k.exceeded);
  }
  return exit_code::ok;
}

int write_trend_and_exit(const HistoryArgs& a) {
  check_last(a.last);
  if (a.out.empty()) throw InvalidInput("--out: required (where trend.md and trend.html go)");
  { const history::HistoryStore readable(a.db); }  // a store that cannot be read touches nothing
  claim_out("history report", a.out, a.out_flags);
  const auto outcome = reports::write_trend({a.db, a.out, a.grid_hash, a.last});
  if (!outcome.plots_written)
    std::cerr << "arcverify: " << outcome.plot_problem << "; the trend was written without plots\n";
  std::cout << outcome.verdict << "\n";
  for (const auto& f : outcome.files) std::cout << "  " << f << "\n";
  return outcome.latest_regressions.empty() ? exit_code::ok : exit_code::new_flags;
}

// `history figure`: a run figure (trend.hpp) of a stored run; bad input names what is allowed.
int record_figure(const HistoryArgs& a) {
  const auto names = history::run_figure_names();
  if (std::find(names.begin(), names.end(), a.figure_name) == names.end()) {
    throw InvalidInput(fmt::format("--name {}: not a run figure; allowed: {}", a.figure_name,
                                   fmt::join(names, ", ")));
  }
  // Every run figure is a share: caught of killable mutants.
  if (!(a.figure_value >= 0.0 && a.figure_value <= 1.0)) {
    throw InvalidInput(fmt::format("--value {}: must be a share in [0, 1]", a.figure_value));
  }
  long long id = 0;
  if (a.figure_run != "latest") {
    std::size_t used = 0;
    try {
      id = std::stoll(a.figure_run, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != a.figure_run.size() || id < 1)
      throw InvalidInput("--run " + a.figure_run + ": must be a run id (history list) or latest");
  }
  history::HistoryStore store(a.db);
  if (id == 0) id = store.latest_id();
  store.set_figure(id, a.figure_name, a.figure_value);
  std::cout << "run " << id << ": " << a.figure_name << " = " << a.figure_value << "\n";
  return exit_code::ok;
}

void add_store_option(CLI::App* cmd, HistoryArgs& a) {
  cmd->add_option("--db", a.db, "the history store (SQLite; created if absent)")->required();
}

}  // namespace

int add_to_history(const std::string& db, const std::string& run_dir) {
  const Summary summary = read_summary(run_dir + "/summary.json");
  history::HistoryStore store(db, history::HistoryStore::Open::create);
  const auto added = store.add_run(summary, run_dir);
  std::cout << (added.already_present ? "already in " : "added to ") << db << " as run " << added.id
            << "\n";
  return exit_code::ok;
}

void add_history_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<HistoryArgs>();
  CLI::App* cmd =
      app.add_subcommand("history", "The store of past runs (SQLite) and the trend across them");
  cmd->require_subcommand(1);

  CLI::App* add =
      cmd->add_subcommand("add", "Append a reported run (its summary.json) to the store");
  add->add_option("run_dir", a->run_dir, "a run's directory, after its report")->required();
  add_store_option(add, *a);
  add->callback([a, &run] { run = [a] { return add_to_history(a->db, a->run_dir); }; });

  CLI::App* figure = cmd->add_subcommand(
      "figure", "Record a figure of a stored run that is no method's (the mutation score)");
  add_store_option(figure, *a);
  figure->add_option("--run", a->figure_run, "the run's id, or latest (default)");
  figure->add_option("--name", a->figure_name, "the figure: mutation_score")->required();
  figure->add_option("--value", a->figure_value, "its value, a share in [0, 1]")->required();
  figure->callback([a, &run] { run = [a] { return record_figure(*a); }; });

  CLI::App* report = cmd->add_subcommand(
      "report",
      "Write trend.md and trend.html. Exit 0: no regression step starts at the latest run, 1: one "
      "does");
  add_store_option(report, *a);
  report->add_option("--out", a->out, "where trend.md and trend.html go")->required();
  add_out_flags(report, "history report", a->out_flags);
  report->add_option("--grid-hash", a->grid_hash, "the grid to follow (default: the latest run's)");
  report->add_option("--last", a->last, "only the last N runs (default: all)");
  report->callback([a, &run] { run = [a] { return write_trend_and_exit(*a); }; });

  CLI::App* list = cmd->add_subcommand("list", "The stored runs, oldest first");
  add_store_option(list, *a);
  list->add_option("--grid-hash", a->grid_hash, "only runs of this grid");
  list->add_option("--last", a->last, "only the last N runs");
  list->callback([a, &run] { run = [a] { return list_runs(*a); }; });

  CLI::App* show = cmd->add_subcommand("show", "One stored run: manifest, figures, flags");
  show->add_option("run", a->run, "the run's id (history list shows them)")->required();
  add_store_option(show, *a);
  show->callback([a, &run] { run = [a] { return show_run(*a); }; });

  add_history_compare_command(cmd, run);
  add_history_publish_command(cmd, run);
}

}  // namespace arcverify::cli

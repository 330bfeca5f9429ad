// `arcverify history compare --db FILE A B`: two stored runs of one series side by side
// (docs/design.md §7); exit 1 when B has new flags or a regression step against A.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "arcverify/history/run_comparison.hpp"
#include "arcverify/results/shell_command.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct CompareArgs {
  std::string db, a, b, format = "text";
};

std::string value_text(const history::FigureRule& rule, const std::optional<double>& v) {
  if (!v) return "-";
  if (!rule.log_scale && !rule.of_hunt) return fmt::format("{:.2f} %", 100 * *v);  // a share
  return fmt::format("{:.3g}", *v);
}

void print_flags(const char* title, const std::vector<history::FlagChange>& flags) {
  fmt::print("{}:{}\n", title, flags.empty() ? " none" : "");
  for (const auto& f : flags) {
    fmt::print("  {:22} {:24} {:>6}  {}, e.g. case {}\n", f.method, f.kind, f.count,
               f.finding.empty() ? "new" : "known: " + f.finding, f.case_id);
    if (f.reproduce) fmt::print("      reproduce: {}\n", *f.reproduce);
  }
}

void print_changes(const char* title, const std::vector<history::TextChange>& changes) {
  fmt::print("{}:{}\n", title, changes.empty() ? " none differ" : "");
  for (const auto& c : changes) fmt::print("  {:16} {} -> {}\n", c.name, c.a, c.b);
}

void print_comparison(const history::RunComparison& c) {
  fmt::print("{}\n", c.verdict());
  fmt::print("grid {}: A run {} ({}, {}), B run {} ({}, {})\n\n", c.b.grid_hash, c.a.id,
             c.a.started, c.a.revision, c.b.id, c.b.started, c.b.revision);
  print_flags("flags that appeared in B", c.appeared);
  print_flags("flags that disappeared from A", c.disappeared);
  fmt::print("\n{:22} {:16} {:>12} {:>12} {:>11}  {}\n", "method", "figure", "A", "B", "change",
             "step");
  for (const auto& f : c.figures) {
    const auto& rule = history::rule_of(f.figure);
    fmt::print("{:22} {:16} {:>12} {:>12} {:>11}  {}\n", f.method, rule.name, value_text(rule, f.a),
               value_text(rule, f.b), f.change_text(),
               f.regression ? "regression" : (f.step ? "improvement" : "-"));
  }
  fmt::print("\n");
  print_changes("library versions", c.versions);
  print_changes("environment", c.environment);
}

int compare_main(const CompareArgs& a) {
  if (a.format != "text" && a.format != "json")
    throw InvalidInput("--format " + a.format + ": must be text or json");
  history::HistoryStore store(a.db);
  const auto c = history::compare_runs(store, history::resolve_run(store, a.a),
                                       history::resolve_run(store, a.b));
  if (a.format == "json")
    std::cout << history::comparison_json(c).dump(2) << "\n";
  else
    print_comparison(c);
  return c.worse() ? exit_code::new_flags : exit_code::ok;
}

}  // namespace

void add_history_compare_command(CLI::App* history, std::function<int()>& run) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = history->add_subcommand(
      "compare",
      "Two stored runs of one series side by side. Exit 0: B has no new flag and no regression "
      "step against A, 1: it has");
  cmd->add_option("--db", a->db, "the history store")->required();
  cmd->add_option("a", a->a, "run A: an id (history list), latest or latest~N")->required();
  cmd->add_option("b", a->b, "run B, the same way")->required();
  cmd->add_option("--format", a->format, "text (default) or json");
  cmd->callback([a, &run] { run = [a] { return compare_main(*a); }; });
}

}  // namespace arcverify::cli

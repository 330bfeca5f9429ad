#include <memory>
#include <optional>

#include "arcverify/history/history_store.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct RunArgs {
  std::string grid, out = "arcverify-run", methods, registry, history;
  reports::ReportOptions report;  // the baseline options
  std::optional<int> jobs;        // unset: the number of cores
  bool resume = false, quiet = false;
  std::vector<std::string> options, candidates;
};

int run_main_job(const RunArgs& a) {
  const Grid grid = grid_from(a.grid, a.methods, a.options, a.candidates);
  // Refused before any work: a store that cannot be opened, a baseline that cannot be read.
  if (!a.history.empty())
    history::HistoryStore check(a.history, history::HistoryStore::Open::create);
  reports::ReportOptions r = a.report;
  r.results_dir = a.out;
  r.registry_path = a.registry;
  reports::check_baseline(r);
  SweepOptions s;
  s.out_dir = a.out;
  s.jobs = jobs_from(a.jobs);
  s.resume = a.resume;
  s.progress = !a.quiet;
  s.command = "arcverify run" + (a.grid.empty() ? "" : " --grid " + a.grid) + " --out " + a.out +
              recorded_arguments(a.methods, a.options, a.candidates);
  sweep_with_summary(grid, s);
  const int verdict = report_and_exit(r);
  if (!a.history.empty()) add_to_history(a.history, a.out);
  return verdict;
}

}  // namespace

void add_run_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "The main job: sweep a grid (default: the built-in grid), then report. Exit 0: no "
      "new flag, 1: new flags");
  cmd->add_option("--grid", a->grid, "grid file (TOML); default: the built-in default grid");
  cmd->add_option("--out", a->out, "output directory (default: arcverify-run)");
  cmd->add_option("--baseline", a->report.baseline_dir,
                  "a previous run's directory, to diff against");
  add_baseline_db_options(cmd, a->report);
  cmd->add_option("--history", a->history,
                  "a history store (SQLite) to append this run to, after its report");
  cmd->add_option("--jobs,-j", a->jobs, "worker processes (default: the number of cores)");
  cmd->add_flag("--resume", a->resume, "complete an interrupted run in --out");
  cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
  cmd->add_option("--methods", a->methods, "comma-separated methods or all (overrides the grid)");
  cmd->add_option("--option,-o", a->options, "method option method.key=value (repeatable)");
  cmd->add_option("--registry", a->registry, "known findings file");
  add_candidate_option(cmd, a->candidates);
  cmd->callback([a, &run] { run = [a] { return run_main_job(*a); }; });
}

}  // namespace arcverify::cli

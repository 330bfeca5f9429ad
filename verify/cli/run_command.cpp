#include <memory>

#include "arcverify/history/history_store.hpp"
#include "arcverify/results/shell_command.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct RunArgs {
  GridArgs grid;
  std::string out = "arcverify-run", registry, history;
  reports::ReportOptions report;  // the baseline options
  int jobs = 1;
  OutFlags out_flags;
  bool quiet = false;
};

int run_main_job(const RunArgs& a) {
  check_jobs(a.jobs);
  std::string shard;
  const Grid grid = sweep_grid(a.grid, a.out, a.out_flags.resume, shard);
  // Refused before any work: a store that cannot be opened, a baseline that cannot be read.
  if (!a.history.empty())
    history::HistoryStore check(a.history, history::HistoryStore::Open::create);
  reports::ReportOptions r = a.report;
  r.results_dir = a.out;
  r.registry_path = a.registry;
  reports::check_baseline(r);
  claim_out("run", a.out, a.out_flags);
  SweepOptions s;
  s.out_dir = a.out;
  s.jobs = a.jobs;
  s.shard = parse_shard(shard);
  s.resume = a.out_flags.resume;
  s.progress = !a.quiet;
  s.command = "arcverify run" + recorded_arguments(a.grid) + " --out " + shell_word(a.out);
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
  add_grid_options(cmd, a->grid);
  cmd->add_option("--out", a->out, "output directory (default: arcverify-run)");
  cmd->add_option("--baseline", a->report.baseline_dir,
                  "a previous run's directory, to diff against");
  add_baseline_db_options(cmd, a->report);
  cmd->add_option("--history", a->history,
                  "a history store (SQLite) to append this run to, after its report");
  add_jobs_option(cmd, a->jobs);
  add_out_flags(cmd, "run", a->out_flags);
  cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
  cmd->add_option("--registry", a->registry, "known findings file");
  cmd->callback([a, &run] { run = [a] { return run_main_job(*a); }; });
}

}  // namespace arcverify::cli

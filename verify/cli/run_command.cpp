#include <memory>
#include <optional>

#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct RunArgs {
  std::string grid, out = "arcverify-run", baseline, methods, registry;
  std::optional<int> jobs;  // unset: the number of cores
  bool resume = false, quiet = false;
  std::vector<std::string> options;
};

int run_main_job(const RunArgs& a) {
  const Grid grid = grid_from(a.grid, a.methods, a.options);
  SweepOptions s;
  s.out_dir = a.out;
  s.jobs = jobs_from(a.jobs);
  s.resume = a.resume;
  s.progress = !a.quiet;
  s.command = "arcverify run" + (a.grid.empty() ? "" : " --grid " + a.grid) + " --out " + a.out +
              recorded_arguments(a.methods, a.options);
  sweep_with_summary(grid, s);
  reports::ReportOptions r;
  r.results_dir = a.out;
  r.baseline_dir = a.baseline;
  r.registry_path = a.registry;
  return report_and_exit(r);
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
  cmd->add_option("--baseline", a->baseline, "a previous run's directory, to diff against");
  cmd->add_option("--jobs,-j", a->jobs, "worker processes (default: the number of cores)");
  cmd->add_flag("--resume", a->resume, "complete an interrupted run in --out");
  cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
  cmd->add_option("--methods", a->methods, "comma-separated methods or all (overrides the grid)");
  cmd->add_option("--option,-o", a->options, "method option method.key=value (repeatable)");
  cmd->add_option("--registry", a->registry, "known findings file");
  cmd->callback([a, &run] { run = [a] { return run_main_job(*a); }; });
}

}  // namespace arcverify::cli

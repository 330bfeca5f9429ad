#include <cstdlib>
#include <memory>
#include <optional>

#include "arcverify/results/shell_command.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct SweepArgs {
  GridArgs grid;
  std::string out;
  int jobs = 1;
  std::string shard;  // empty: 1/1, or with --resume the recorded shard; auto: the engine's
  std::optional<int> shard_count;  // with --shard auto; none: not given
  OutFlags out_flags;
  bool quiet = false;
};

int sweep_main(const SweepArgs& a) {
  check_jobs(a.jobs);
  if (a.shard_count && a.shard != "auto")
    throw InvalidInput("--shard-count " + std::to_string(*a.shard_count) +
                       ": goes with --shard auto");
  // Given, it is a count: 0 is refused as such, not taken for "not given".
  if (a.shard_count && (*a.shard_count < 1 || *a.shard_count > limits::shards_max))
    throw InvalidInput("--shard-count " + std::to_string(*a.shard_count) + ": must be from 1 to " +
                       std::to_string(limits::shards_max));
  std::string shard =
      a.shard == "auto" ? shard_from_environment(a.shard_count.value_or(0), ::getenv) : a.shard;
  Grid grid = sweep_grid(a.grid, a.out, a.out_flags.resume, shard);
  claim_out("sweep", a.out, a.out_flags);
  SweepOptions options;
  options.out_dir = a.out;
  options.jobs = a.jobs;
  options.shard = parse_shard(shard);
  options.resume = a.out_flags.resume;
  options.progress = !a.quiet;
  options.command = "arcverify sweep" + recorded_arguments(a.grid) + " --out " + shell_word(a.out) +
                    " --shard " + shard;
  sweep_with_summary(grid, options);
  return exit_code::ok;
}

}  // namespace

void add_sweep_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run every case of a grid with every method, streaming results to DIR");
  add_grid_options(cmd, args->grid);
  cmd->add_option("--out", args->out, "output directory: results.jsonl, manifest.json")->required();
  add_jobs_option(cmd, args->jobs);
  cmd->add_option("--shard", args->shard,
                  "run slice K of N (1-based), e.g. 3/10; default 1/1, or with --resume the "
                  "recorded one; auto: from the job engine's environment (Slurm array, "
                  "Kubernetes Indexed Job, HTCondor: docs/design.md §4.4)");
  cmd->add_option("--shard-count", args->shard_count,
                  "with --shard auto: the number of shards where the engine does not say it "
                  "(a Kubernetes Job's completions, HTCondor's queue N)");
  add_out_flags(cmd, "sweep", args->out_flags);
  cmd->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  cmd->callback([args, &run] { run = [args] { return sweep_main(*args); }; });
}

}  // namespace arcverify::cli

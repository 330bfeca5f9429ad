#include <memory>
#include <optional>

#include "arcverify/sweep/sweep.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct SweepArgs {
  std::string grid;
  std::string out;
  std::optional<int> jobs;  // unset: the number of cores
  std::string shard = "1/1";
  bool resume = false;
  bool quiet = false;
  std::string methods;
  std::vector<std::string> options, candidates;
};

}  // namespace

void add_sweep_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run every case of a grid with every method, streaming results to DIR");
  cmd->add_option("--grid", args->grid, "grid file (TOML); default: the built-in default grid");
  cmd->add_option("--out", args->out, "output directory: results.jsonl, manifest.json")->required();
  cmd->add_option("--jobs,-j", args->jobs, "worker processes (default: the number of cores)");
  cmd->add_option("--shard", args->shard, "run slice K of N (1-based), e.g. 3/10; default 1/1");
  cmd->add_flag("--resume", args->resume, "complete an interrupted sweep in --out");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  cmd->add_option("--methods", args->methods,
                  "comma-separated methods or all (overrides the grid)");
  cmd->add_option("--option,-o", args->options, "method option method.key=value (repeatable)");
  add_candidate_option(cmd, args->candidates);
  cmd->callback([args, &run] {
    run = [args] {
      Grid grid = grid_from(args->grid, args->methods, args->options, args->candidates);
      SweepOptions options;
      options.out_dir = args->out;
      options.jobs = jobs_from(args->jobs);
      options.shard = parse_shard(args->shard);
      options.resume = args->resume;
      options.progress = !args->quiet;
      options.command = "arcverify sweep" + (args->grid.empty() ? "" : " --grid " + args->grid) +
                        " --out " + args->out + " --shard " + args->shard +
                        recorded_arguments(args->methods, args->options, args->candidates);
      sweep_with_summary(grid, options);
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli

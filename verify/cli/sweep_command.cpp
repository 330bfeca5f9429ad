#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>

#include "arcverify/verify/grid.hpp"
#include "arcverify/verify/merge.hpp"
#include "arcverify/verify/sweep.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct SweepArgs {
  std::string grid;
  std::string out;
  int jobs = 0;
  std::string shard = "1/1";
  bool resume = false;
  bool quiet = false;
  std::string methods;
  std::vector<std::string> options;
};

}  // namespace

int default_jobs() {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? static_cast<int>(cores) : 1;
}

Grid grid_from(const std::string& path, const std::string& methods,
               const std::vector<std::string>& options) {
  Grid grid = path.empty() ? default_grid() : load_grid_file(path);
  if (!methods.empty()) set_methods(grid, parse_method_list(methods));
  if (!options.empty()) {
    for (const auto& o : options) add_override(grid.options, o);
    refresh_hash(grid);
  }
  return grid;
}

SweepSummary sweep_with_summary(const Grid& grid, const SweepOptions& options) {
  const SweepSummary s = run_sweep(grid, options);
  std::cerr << fmt::format(
      "sweep: {} results written ({} not ok), {} already present, {} expected; {:.1f} s wall, "
      "{:.1f} results/s\n",
      s.written, s.not_ok, s.skipped, s.expected, s.wall_time_s,
      s.wall_time_s > 0 ? s.written / s.wall_time_s : 0.0);
  return s;
}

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
  cmd->callback([args, &run] {
    run = [args] {
      Grid grid = grid_from(args->grid, args->methods, args->options);
      SweepOptions options;
      options.out_dir = args->out;
      options.jobs = args->jobs > 0 ? args->jobs : default_jobs();
      if (args->jobs < 0)
        throw InvalidInput("--jobs must be >= 1, got " + std::to_string(args->jobs));
      options.shard = parse_shard(args->shard);
      options.resume = args->resume;
      options.progress = !args->quiet;
      options.command = "arcverify sweep" + (args->grid.empty() ? "" : " --grid " + args->grid) +
                        " --out " + args->out + " --shard " + args->shard;
      sweep_with_summary(grid, options);
      return exit_code::ok;
    };
  });
}

void add_merge_command(CLI::App& app, std::function<int()>& run) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shards of one grid into one run; refuses mismatches and gaps");
  cmd->add_option("dirs", *dirs, "shard output directories")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->callback([dirs, out, &run] {
    run = [dirs, out] {
      const auto s = merge_sweeps(*dirs, *out);
      std::cerr << fmt::format("merge: {} shards, {} results -> {}\n", s.shards, s.lines, *out);
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli

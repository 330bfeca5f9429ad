// What sweep and run share: their options, declared once; the grid with the command line's
// overrides, or the one a resumed run records; and the one-line summary of a finished sweep.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/shell_command.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "commands.hpp"

namespace arcverify::cli {

void add_grid_options(CLI::App* cmd, GridArgs& args) {
  cmd->add_option("--grid", args.grid,
                  "grid file (TOML); default: the built-in default grid, or with --resume the "
                  "grid the run records");
  cmd->add_option("--methods", args.methods, "comma-separated methods or all (overrides the grid)");
  cmd->add_option("--option,-o", args.options, "method option method.key=value (repeatable)");
  add_candidate_option(cmd, args.candidates);
}

void add_jobs_option(CLI::App* cmd, int& jobs) {
  jobs = default_jobs();
  cmd->add_option("--jobs,-j", jobs, "worker processes (default: the number of cores)");
}

Grid grid_from(const GridArgs& args) {
  Grid grid = args.grid.empty() ? default_grid() : load_grid_file(args.grid);
  if (!args.methods.empty()) set_methods(grid, parse_method_list(args.methods));
  for (const auto& c : args.candidates) add_grid_candidate(grid, parse_candidate_argument(c));
  if (!args.options.empty()) {
    for (const auto& o : args.options) add_override(grid.options, o);
    refresh_hash(grid);
  }
  greet_candidates(grid);
  return grid;
}

Grid sweep_grid(const GridArgs& args, const std::string& out, bool resume, std::string& shard) {
  const std::string manifest_path = out + "/manifest.json";
  const bool as_given = !args.grid.empty() || !args.methods.empty() || !args.options.empty() ||
                        !args.candidates.empty();
  if (!resume || as_given || !std::filesystem::exists(manifest_path)) {
    if (shard.empty()) shard = "1/1";
    return grid_from(args);
  }
  const Manifest manifest = read_manifest(manifest_path);
  Grid grid = recorded_grid(manifest, manifest_path);
  if (shard.empty()) {
    shard = std::to_string(manifest.shard.k) + "/" + std::to_string(manifest.shard.n);
  }
  greet_candidates(grid);
  return grid;
}

void greet_candidates(Grid& grid) {
  for (const auto& c : grid.candidates) grid.hellos[c.name] = greet_candidate(c);
}

void add_candidate_option(CLI::App* cmd, std::vector<std::string>& candidates) {
  cmd->add_option("--candidate", candidates,
                  "an external candidate NAME=COMMAND (repeatable; split like a shell, run "
                  "without one; protocol: docs/design.md §6)");
}

std::string recorded_arguments(const GridArgs& args) {
  std::string text = args.grid.empty() ? "" : " --grid " + shell_word(args.grid);
  if (!args.methods.empty()) text += " --methods " + shell_word(args.methods);
  for (const auto& o : args.options) text += " -o " + shell_word(o);
  for (const auto& c : args.candidates) text += " --candidate " + shell_word(c);
  return text;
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

}  // namespace arcverify::cli

// What sweep and run share: the grid with the command line's overrides, the worker count, and
// the one-line summary of a finished sweep.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "commands.hpp"

namespace arcverify::cli {

int default_jobs() {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? static_cast<int>(cores) : 1;
}

int jobs_from(std::optional<int> requested) {
  if (!requested) return default_jobs();
  if (*requested < 1 || *requested > limits::jobs_max) {
    throw InvalidInput("--jobs must be in [1, " + std::to_string(limits::jobs_max) + "], got " +
                       std::to_string(*requested));
  }
  return *requested;
}

Grid grid_from(const std::string& path, const std::string& methods,
               const std::vector<std::string>& options,
               const std::vector<std::string>& candidates) {
  Grid grid = path.empty() ? default_grid() : load_grid_file(path);
  if (!methods.empty()) set_methods(grid, parse_method_list(methods));
  for (const auto& c : candidates) add_grid_candidate(grid, parse_candidate_argument(c));
  if (!options.empty()) {
    for (const auto& o : options) add_override(grid.options, o);
    refresh_hash(grid);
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

std::string recorded_arguments(const std::string& methods, const std::vector<std::string>& options,
                               const std::vector<std::string>& candidates) {
  std::string text = methods.empty() ? "" : " --methods " + methods;
  for (const auto& o : options) text += " -o " + o;
  for (const auto& c : candidates) text += " --candidate '" + c + "'";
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

#pragma once
// The subcommands of `arcverify`. Each registers itself on the app and returns the exit code
// through a callback: 0 success, 1 new flags, 2 bad input, 3 internal failure.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "arcverify/verify/grid.hpp"
#include "arcverify/verify/sweep.hpp"

namespace arcverify::cli {

namespace exit_code {
inline constexpr int ok = 0;
inline constexpr int new_flags = 1;
inline constexpr int bad_input = 2;
inline constexpr int internal_failure = 3;
}  // namespace exit_code

// Sets `run` to the subcommand's action when it is chosen.
void add_solve_command(CLI::App& app, std::function<int()>& run);
void add_sweep_command(CLI::App& app, std::function<int()>& run);
void add_merge_command(CLI::App& app, std::function<int()>& run);
void add_report_commands(CLI::App& app, std::function<int()>& run);

// Shared by sweep and run.
int default_jobs();
Grid grid_from(const std::string& path, const std::string& methods,
               const std::vector<std::string>& options);
SweepSummary sweep_with_summary(const Grid& grid, const SweepOptions& options);

}  // namespace arcverify::cli

#pragma once
// The subcommands of `arcverify`. Each registers itself on the app and returns the exit code
// through a callback: 0 success, 1 new flags, 2 bad input, 3 internal failure.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "arcverify/reports/report.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "out_policy.hpp"

namespace arcverify::cli {

namespace exit_code {
inline constexpr int ok = 0;
inline constexpr int new_flags = 1;
inline constexpr int bad_input = 2;
inline constexpr int internal_failure = 3;
inline constexpr int interrupted = 130;  // the shell's convention for a run stopped by SIGINT
}  // namespace exit_code

// Each sets `run` to the subcommand's action when it is chosen.
void add_solve_command(CLI::App& app, std::function<int()>& run);
void add_sweep_command(CLI::App& app, std::function<int()>& run);
void add_merge_command(CLI::App& app, std::function<int()>& run);
void add_report_command(CLI::App& app, std::function<int()>& run);
void add_run_command(CLI::App& app, std::function<int()>& run);
void add_paper_command(CLI::App& app, std::function<int()>& run);
void add_selftest_command(CLI::App& app, std::function<int()>& run);
void add_history_command(CLI::App& app, std::function<int()>& run);
void add_bundle_command(CLI::App& app, std::function<int()>& run);
void add_reproduce_command(CLI::App& app, std::function<int()>& run);
void add_checks_command(CLI::App& app, std::function<int()>& run);
void add_options_command(CLI::App& app, std::function<int()>& run);
void add_completion_command(CLI::App& app, std::function<int()>& run);
void add_hunt_command(CLI::App& app, std::function<int()>& run);
// `history compare` and `history publish`, under `history` (history_compare_command.cpp,
// history_publish_command.cpp).
void add_history_compare_command(CLI::App* history, std::function<int()>& run);
void add_history_publish_command(CLI::App* history, std::function<int()>& run);

// Shared by sweep and run (sweep_settings.cpp): each option declared once, here.
// --grid, --methods, -o and --candidate as given.
struct GridArgs {
  std::string grid;  // empty: the built-in default grid
  std::string methods;
  std::vector<std::string> options, candidates;
};
void add_grid_options(CLI::App* cmd, GridArgs& args);
// --jobs,-j: worker processes, default the number of cores (default_jobs, verify/sweep).
void add_jobs_option(CLI::App* cmd, int& jobs);
// The grid with --methods, --candidate and -o applied; every candidate greeted (one that fails
// its hello is refused here, before anything is written).
Grid grid_from(const GridArgs& args);
// The grid of a sweep into `out`: with --resume and neither --grid nor an override, the one the
// run's manifest records (expanded again, its candidates greeted; `shard`, when empty, becomes
// the recorded one); otherwise grid_from, which the sweep's resume checks against the record.
Grid sweep_grid(const GridArgs& args, const std::string& out, bool resume, std::string& shard);
void greet_candidates(Grid& grid);
// --candidate NAME=COMMAND on solve, sweep and run.
void add_candidate_option(CLI::App* cmd, std::vector<std::string>& candidates);
SweepSummary sweep_with_summary(const Grid& grid, const SweepOptions& options);
// " --grid FILE --methods LIST -o m.k=v --candidate ..." as given, for the manifest's command.
std::string recorded_arguments(const GridArgs& args);

// solve --check (solve_check.cpp): the case judged by the report's comparison.
struct SolveCheck {
  bool on = false;
  std::vector<std::string> tolerances;  // METHOD.s_max_rel=X, METHOD.feasibility=X
  std::string registry;                 // empty: the default registry
};
void add_check_options(CLI::App* cmd, SolveCheck& check);
// Prints a line per flag ("FLAG method kind: size X tolerance Y") and the count; returns 1 when
// a flag is new, 0 otherwise. Throws InvalidInput for a bad --tolerance or registry.
int check_solved_case(const SolveCheck& check, const Problem& problem,
                      const std::vector<MethodResult>& results, std::ostream& out);

// Shared by report and run (report_command.cpp): prints the verdict and the files.
int report_and_exit(const reports::ReportOptions& options);
// --baseline-db FILE --baseline-run ID|latest on report and run.
void add_baseline_db_options(CLI::App* cmd, reports::ReportOptions& options);

// Shared by history add and run --history (history_command.cpp): appends RUN_DIR's
// summary.json to the store DB and says under which id.
int add_to_history(const std::string& db, const std::string& run_dir);

}  // namespace arcverify::cli

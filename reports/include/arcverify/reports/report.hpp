#pragma once
// Documents from results and flags: every file the table of outputs says the report writes
// (arcverify/results/run_outputs.hpp: summary.json, report.md, report.html with inline SVG plots,
// results.csv, junit.xml, profiles.csv), the baseline diff; and the paper reproduction.
#include <string>
#include <vector>

namespace arcverify::reports {

struct ReportOptions {
  std::string results_dir;            // holds results.jsonl and manifest.json
  std::string out_dir;                // where the documents go (default: results_dir)
  std::string baseline_dir;           // optional: a previous report (its summary.json)
  std::string baseline_db;            // optional, instead: a history store...
  std::string baseline_run;           // ...and the id of its run to compare with, or "latest"
  std::string registry_path;          // known findings (default: default_registry_path())
  std::string program = "arcverify";  // first word of each flag's reproduce (program_word)
};

struct ReportOutcome {
  long long new_flags = 0;
  long long known_flags = 0;
  long long stale_findings = 0;
  long long missing = 0;  // (case, method) of the grid with no result: the sweep is incomplete
  bool plots_written = false;
  std::string plot_problem;                     // why there are no plots
  std::vector<std::string> files;               // the paths written, in the table of outputs' order
  std::string verdict;                          // one line
  std::vector<std::string> candidate_verdicts;  // "candidate NAME: PASS: ..." per candidate
};

// Throws InvalidInput for bad input (missing files, bad registry) and std::runtime_error for
// internal failure.
ReportOutcome write_report(const ReportOptions& options);

std::string default_registry_path();

// Reads the baseline the options name (if any) and drops it: throws InvalidInput as
// write_report would, so that `run` can refuse a bad baseline before it sweeps.
void check_baseline(const ReportOptions& options);

struct PaperOutcome {
  bool reproduced = false;
  std::string verdict;
  std::string
      best_possible;  // one line: the example against the physical limit (docs/science.md §4)
  bool plots_written = false;
  std::string plot_problem;
  std::vector<std::string> files;
};

// The paper's example (t_f = 5 s, Phi = 1 m/s^2, c = 1 m; n = 3, 4, 5) against its printed
// values, Fig. 2 reproduced, and each erratum shown where it bites.
PaperOutcome write_paper(const std::string& out_dir);

}  // namespace arcverify::reports

#include <csignal>
#include <iostream>
#include <memory>

#include "arcverify/results/run_outputs.hpp"
#include "arcverify/results/shell_command.hpp"
#include "commands.hpp"

namespace arcverify::cli {

int report_and_exit(const reports::ReportOptions& given) {
  // Past a file size limit a write then fails with EFBIG, and its writer says which file, where
  // SIGXFSZ would end the process without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  reports::ReportOptions options = given;
  options.program = this_program_word();
  const auto r = reports::write_report(options);
  if (!r.plots_written) {
    std::cerr << "arcverify: " << r.plot_problem << "; the report was written without plots\n";
  }
  std::cout << r.verdict << "\n";
  for (const auto& v : r.candidate_verdicts) std::cout << "  " << v << "\n";
  for (const auto& f : r.files) std::cout << "  " << f << "\n";
  if (r.stale_findings > 0) {
    std::cout << "  " << r.stale_findings
              << " registry entries matched nothing where their method ran (stale; report.md's "
                 "Known findings names them)\n";
  }
  // An incomplete sweep is not a pass, whatever the registry says of its missing results.
  return r.new_flags == 0 && r.missing == 0 ? exit_code::ok : exit_code::new_flags;
}

void add_baseline_db_options(CLI::App* cmd, reports::ReportOptions& o) {
  cmd->add_option("--baseline-db", o.baseline_db,
                  "a history store, to diff against one of its runs");
  cmd->add_option("--baseline-run", o.baseline_run, "with --baseline-db: the run's id, or latest");
}

void add_report_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<reports::ReportOptions>();
  auto out_flags = std::make_shared<OutFlags>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Compare a sweep's results with certified; write " +
                    run_output_names(OutputWriter::report) +
                    ". Exit 0: no new flag, 1: new flags. "
                    "The rows wait in a temporary file in TMPDIR (one record a result)");
  cmd->footer(run_outputs_text());
  cmd->add_option("dir", o->results_dir, "sweep directory (results.jsonl, manifest.json)")
      ->required();
  cmd->add_option("--out", o->out_dir, "where the documents go (default: the sweep directory)");
  cmd->add_option("--baseline", o->baseline_dir, "a previous report's directory, to diff against");
  add_out_flags(cmd, "report", *out_flags);
  add_baseline_db_options(cmd, *o);
  cmd->add_option("--registry", o->registry_path,
                  "known findings (default: " + reports::default_registry_path() + ")");
  cmd->callback([o, out_flags, &run] {
    run = [o, out_flags] {
      // Without --out the report goes beside the run's results, whose report it replaces.
      if (!o->out_dir.empty() && o->out_dir != o->results_dir) {
        claim_out("report", o->out_dir, *out_flags);
      }
      return report_and_exit(*o);
    };
  });
}

}  // namespace arcverify::cli

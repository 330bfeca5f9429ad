#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "arcverify/reports/report.hpp"
#include "arcverify/verify/comparison.hpp"
#include "arcverify/verify/selftest.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

int report_and_exit(const reports::ReportOptions& options) {
  const auto r = reports::write_report(options);
  if (!r.plots_written) {
    std::cerr << "arcverify: " << r.plot_problem << "; the report was written without plots\n";
  }
  std::cout << r.verdict << "\n";
  for (const auto& f : r.files) std::cout << "  " << f << "\n";
  if (r.stale_findings > 0) {
    std::cout << "  " << r.stale_findings << " registry entries matched nothing (stale)\n";
  }
  return r.new_flags == 0 ? exit_code::ok : exit_code::new_flags;
}

}  // namespace

void add_report_commands(CLI::App& app, std::function<int()>& run) {
  {
    auto o = std::make_shared<reports::ReportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "report",
        "Compare a sweep's results with certified; write report.md, report.html, "
        "results.csv, summary.json, junit.xml. Exit 0: no new flag, 1: new flags");
    cmd->add_option("dir", o->results_dir, "sweep directory (results.jsonl, manifest.json)")
        ->required();
    cmd->add_option("--out", o->out_dir, "where the documents go (default: the sweep directory)");
    cmd->add_option("--baseline", o->baseline_dir,
                    "a previous report's directory, to diff against");
    cmd->add_option("--registry", o->registry_path,
                    "known findings (default: " + reports::default_registry_path() + ")");
    cmd->callback([o, &run] { run = [o] { return report_and_exit(*o); }; });
  }
  {
    struct RunArgs {
      std::string grid, out = "arcverify-run", baseline, methods, registry;
      int jobs = 0;
      bool resume = false, quiet = false;
      std::vector<std::string> options;
    };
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
    cmd->callback([a, &run] {
      run = [a] {
        const Grid grid = grid_from(a->grid, a->methods, a->options);
        SweepOptions s;
        s.out_dir = a->out;
        if (a->jobs < 0) throw InvalidInput("--jobs must be >= 1, got " + std::to_string(a->jobs));
        s.jobs = a->jobs > 0 ? a->jobs : default_jobs();
        s.resume = a->resume;
        s.progress = !a->quiet;
        s.command =
            "arcverify run" + (a->grid.empty() ? "" : " --grid " + a->grid) + " --out " + a->out;
        sweep_with_summary(grid, s);
        reports::ReportOptions r;
        r.results_dir = a->out;
        r.baseline_dir = a->baseline;
        r.registry_path = a->registry;
        return report_and_exit(r);
      };
    });
  }
  {
    auto out = std::make_shared<std::string>("arcverify-paper");
    CLI::App* cmd = app.add_subcommand(
        "paper",
        "Reproduce the paper's example and Fig. 2, show each erratum, print a verdict. "
        "Exit 0: reproduced, 1: not");
    cmd->add_option("--out", *out,
                    "output directory for paper.md and paper.html (default: arcverify-paper)");
    cmd->callback([out, &run] {
      run = [out] {
        const auto p = reports::write_paper(*out);
        if (!p.plots_written)
          std::cerr << "arcverify: " << p.plot_problem << "; Fig. 2 not drawn\n";
        std::cout << p.verdict << "\n";
        for (const auto& f : p.files) std::cout << "  " << f << "\n";
        return p.reproduced ? exit_code::ok : exit_code::new_flags;
      };
    });
  }
  {
    auto registry = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "selftest",
        "Plant known faults, run the comparison on a small grid, print which were "
        "caught. Exit 0: all caught and the clean run clean");
    cmd->add_option("--registry", *registry, "known findings file");
    cmd->callback([registry, &run] {
      run = [registry] {
        const auto r = run_selftest(
            load_registry(registry->empty() ? reports::default_registry_path() : *registry));
        std::cout << fmt::format("selftest: clean run over {} cases: {} new flags, {} known\n",
                                 r.cases, r.clean_new_flags, r.clean_known_flags);
        for (const auto& e : r.clean_flag_examples) std::cout << "  unexpected: " << e << "\n";
        for (const auto& f : r.faults) {
          std::cout << fmt::format("  {:<22} {:<8} {} ({} on {}){}\n", f.name,
                                   f.caught ? "caught" : "MISSED", f.description, f.method,
                                   f.case_id, f.caught ? " as " + f.caught_as : "");
        }
        std::cout << (r.passed() ? "selftest: PASS\n" : "selftest: FAIL\n");
        return r.passed() ? exit_code::ok : exit_code::new_flags;
      };
    });
  }
}

}  // namespace arcverify::cli

#include "arcverify/reports/report.hpp"
#include "arcverify/results/output_directory.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/results/run_outputs.hpp"

#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "arcverify/sweep/shard.hpp"
#include "baseline.hpp"
#include "best_possible_section.hpp"
#include "candidate_verdicts.hpp"
#include "junit.hpp"
#include "plots.hpp"
#include "profiles.hpp"
#include "profiles_section.hpp"
#include "report_document.hpp"
#include "results_csv.hpp"
#include "summary_json.hpp"
#include "triage.hpp"

namespace arcverify::reports {
namespace {

// A row for every (case, method) of the run's grid and shard that has no result on disk: an
// unfinished sweep is not a pass, and each missing result is a flag of its own. Returns their
// number.
long long add_missing_rows(const Grid& grid, const Shard& shard, ResultIntake& intake) {
  long long missing = 0;
  for (std::size_t i = 0; i < grid.cases.size(); ++i) {
    if (!in_shard(i, shard)) continue;
    const GridCase& c = grid.cases[i];
    const std::string id = c.id();
    for (const auto& m : grid.methods) {
      if (intake.has(id, m)) continue;
      MethodResult r;
      r.method = m;
      r.status = Status::missing;
      r.message = "no result: the sweep did not finish this case (--resume completes it)";
      clear_numbers(r);
      r.wall_time_s = 0.0;
      intake.add({id, c.problem, r});
      ++missing;
    }
  }
  return missing;
}

// The results file, one row at a time, into the comparison's first pass.
ResultIntake take_results(const std::string& path) {
  ResultIntake intake;
  scan_results(path, [&](ResultRow&& row) { return intake.add(row); });
  return intake;
}

std::string verdict_line(const Comparison& cmp, long long missing) {
  const std::string flags =
      cmp.new_flags == 0
          ? fmt::format("no new flags ({} known flags, all expected by the registry)",
                        cmp.known_flags)
          : fmt::format("{} new flags ({} known)", cmp.new_flags, cmp.known_flags);
  if (missing > 0) {
    return fmt::format("INCOMPLETE: {} of {} results missing (resume the sweep); {}", missing,
                       cmp.rows.size(), flags);
  }
  return (cmp.new_flags == 0 ? "PASS: " : "FAIL: ") + flags;
}

std::vector<Plot> draw_plots(const Comparison& cmp, const std::vector<ProfileCurve>& profiles,
                             ReportOutcome& outcome) {
  Plotter plotter;
  std::vector<Plot> plots;
  if (plotter.available()) {
    for (auto make : {+[](Plotter&p, const Comparison&) { return figure2(p); },
                      +[](Plotter&p, const Comparison&c) { return regime_map(p, c); },
                      +[](Plotter&p, const Comparison&c) { return error_maps(p, c); },
                      +[](Plotter&p, const Comparison&c) { return time_per_method(p, c); },
                      +[](Plotter&p, const Comparison&c) { return best_possible_plot(p, c); }}) {
      if (auto plot = make(plotter, cmp)) plots.push_back(std::move(*plot));
    }
    for (const char* profile : {"performance", "accuracy"}) {
      if (auto plot = profile_plot(plotter, profiles, profile)) plots.push_back(std::move(*plot));
    }
  }
  // A plot with nothing to draw (no optimizer rows, no limit) is skipped, not a failure; a
  // failed render leaves its reason in problem().
  outcome.plots_written = plotter.available() && plotter.problem().empty();
  if (!outcome.plots_written) {
    outcome.plot_problem =
        plotter.problem().empty() ? "some plots could not be drawn" : plotter.problem();
  }
  return plots;
}

// What the report's files are made from.
struct ReportFiles {
  const Document& doc;
  const Summary& summary;
  const Comparison& cmp;
  const ReproduceContext& reproduce;
  const std::vector<ProfileCurve>& curves;
};

// One entry of the table of outputs (run_outputs.hpp): a file the table says the report writes.
void write_output(RunOutput output, const std::string& path, const ReportFiles& f) {
  switch (output) {
    case RunOutput::summary:
      return write_summary(path, f.summary);
    case RunOutput::report_md:
      return write_text_atomically(path, to_markdown(f.doc));
    case RunOutput::report_html:
      return write_text_atomically(path, to_html(f.doc));
    case RunOutput::results_csv:
      return write_results_csv(path, f.cmp, f.reproduce);
    case RunOutput::junit:
      return write_text_atomically(path, junit_xml(f.cmp));
    case RunOutput::profiles:
      return write_text_atomically(path, profiles_csv(f.curves));
    case RunOutput::manifest:
    case RunOutput::results:
      break;
  }
  throw std::logic_error("the report does not write " + std::string(run_output_spec(output).name));
}

}  // namespace

std::string default_registry_path() {
  return ARCVERIFY_REGISTRY;
}

void check_baseline(const ReportOptions& options) {
  load_baseline(options);
}

ReportOutcome write_report(const ReportOptions& options) {
  const std::string out_dir = options.out_dir.empty() ? options.results_dir : options.out_dir;
  const Baseline base = load_baseline(options);
  const Manifest manifest = read_manifest(options.results_dir + "/manifest.json");
  // Its candidates are methods of its results.
  register_run_candidates(manifest, options.results_dir);
  const std::string registry_path =
      options.registry_path.empty() ? default_registry_path() : options.registry_path;
  ResultIntake intake = take_results(options.results_dir + "/results.jsonl");
  const Grid grid = recorded_grid(manifest, options.results_dir);
  const ToleranceOverrides& overrides = grid.tolerances;
  const long long missing = add_missing_rows(grid, {manifest.shard.k, manifest.shard.n}, intake);
  const Comparison cmp = compare(std::move(intake), overrides, load_registry(registry_path));
  const ReproduceContext reproduce =
      reproduce_context(grid, options.registry_path, options.program);
  const Triage triage = run_triage(cmp, reproduce, registry_path);
  make_output_directory(out_dir);

  ReportOutcome outcome;
  outcome.new_flags = cmp.new_flags;
  outcome.known_flags = cmp.known_flags;
  for (const auto& k : cmp.registry) outcome.stale_findings += k.stale;
  outcome.missing = missing;
  outcome.verdict = verdict_line(cmp, outcome.missing);
  for (const auto& v : candidate_verdicts(cmp, manifest))
    outcome.candidate_verdicts.push_back("candidate " + v.name + ": " + v.verdict);

  Summary summary = summary_of(cmp, manifest, outcome.verdict, overrides);
  add_reproduce_and_triage(summary, cmp, reproduce, triage);
  const BaselineDiff baseline = diff_baseline(base, summary);
  summary.baseline = baseline;
  const std::vector<ProfileCurve> curves = profiles(profile_input(cmp));
  const std::vector<Plot> plots = draw_plots(cmp, curves, outcome);
  summary.plots = Summary::Plots{static_cast<long long>(plots.size()), outcome.plot_problem};

  const Document doc =
      report_document({cmp, manifest, outcome.verdict, registry_path, plots, outcome.plot_problem,
                       baseline, base.source, overrides, curves, reproduce, triage});
  // Every file of the table of outputs that the report writes, in the table's order.
  const ReportFiles files{doc, summary, cmp, reproduce, curves};
  for (const RunOutputSpec& o : run_output_table()) {
    if (o.writer != OutputWriter::report) continue;
    const std::string path = out_dir + "/" + std::string(o.name);
    write_output(o.output, path, files);
    outcome.files.push_back(path);
  }
  return outcome;
}

}  // namespace arcverify::reports

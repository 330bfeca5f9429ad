#include "arcverify/reports/trend_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "arcverify/history/trend.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/output_directory.hpp"
#include "document.hpp"
#include "text_format.hpp"
#include "trend_plot.hpp"

namespace arcverify::reports {
namespace {

using history::Trend;

std::string value_text(const history::FigureRule& rule, double v) {
  if (rule.figure == history::Figure::ok_rate || rule.figure == history::Figure::mutation_score)
    return fmt::format("{:.2f} %", 100 * v);
  if (rule.figure == history::Figure::median_time) return seconds(v);
  return fmt::format("{:.3g}", v);
}

std::string changes_at(const Trend& t, std::size_t run) {
  std::string out;
  for (const auto& c : t.version_changes)
    if (c.run == run)
      out += (out.empty() ? "" : "; ") + c.library + " " + c.before + " → " + c.after;
  return out;
}

void runs_table(Document& doc, const Trend& t) {
  Table table{{"#", "run", "started", "revision", "host", "cases", "verdict", "library changes"},
              {}};
  for (std::size_t i = 0; i < t.runs.size(); ++i) {
    const auto& r = t.runs[i];
    table.rows.push_back({std::to_string(i + 1), std::to_string(r.id), r.started, r.revision,
                          r.host, std::to_string(r.cases), r.verdict, changes_at(t, i)});
  }
  doc.heading("Runs");
  doc.table(std::move(table));
}

void steps_table(Document& doc, const Trend& t) {
  Table table{{"method", "figure", "at run", "before", "after", "kind"}, {}};
  for (const auto& s : t.series) {
    const auto& rule = history::rule_of(s.figure);
    for (const auto& step : s.steps) {
      table.rows.push_back({s.method, rule.name,
                            fmt::format("#{} ({})", step.run + 1, run_label(t.runs[step.run])),
                            value_text(rule, step.before), value_text(rule, step.after),
                            std::string(step.regression ? "regression" : "improvement") +
                                (step.tentative ? " (started by the latest run: tentative)" : "")});
    }
  }
  doc.heading("Steps");
  if (table.rows.empty()) {
    doc.paragraph("No step: every figure stayed at its level.");
  } else {
    doc.table(std::move(table));
  }
}

void figure_section(Document& doc, Plotter& plotter, const Trend& t,
                    const history::FigureRule& rule) {
  // A run figure no run recorded (the mutation score before its first weekly run): no section.
  if (std::none_of(t.series.begin(), t.series.end(),
                   [&](const history::TrendSeries& s) { return s.figure == rule.figure; }))
    return;
  doc.heading(rule.label);
  if (auto p = trend_plot(plotter, t, rule.figure)) doc.plot(std::move(*p));
  Table table{{"method", "first", "latest", "steps"}, {}};
  for (const auto& s : t.series) {
    if (s.figure != rule.figure) continue;
    auto first =
        std::find_if(s.values.begin(), s.values.end(), [](auto v) { return v.has_value(); });
    const auto& latest = s.values.back();
    table.rows.push_back({s.method, first == s.values.end() ? "–" : value_text(rule, **first),
                          latest ? value_text(rule, *latest) : "–",
                          std::to_string(s.steps.size())});
  }
  doc.table(std::move(table));
}

std::string verdict_of(const Trend& t) {
  if (t.latest_regressions.empty()) return "TREND OK: the latest run starts no regression step";
  std::string what;
  for (const auto& r : t.latest_regressions) what += (what.empty() ? "" : ", ") + r;
  return fmt::format("TREND REGRESSION: the latest run (#{}, {}) starts a step: {}", t.runs.size(),
                     t.runs.back().revision, what);
}

Document trend_document(const Trend& t, const TrendOptions& o, Plotter& plotter,
                        const std::string& verdict) {
  Document doc;
  doc.title = "arcverify trend";
  doc.html_name = "trend.html";
  doc.paragraph("**" + verdict + "**");
  doc.paragraph(
      fmt::format("Store `{}`, grid `{}`: {} runs, {} to {}{}. Options: --grid-hash {}, --last {}.",
                  o.db, t.grid_hash, t.runs.size(), t.runs.front().started, t.runs.back().started,
                  t.other_grid_runs > 0
                      ? fmt::format("; {} stored runs of other grids left out", t.other_grid_runs)
                      : std::string(),
                  o.grid_hash.empty() ? "(the latest run's grid)" : o.grid_hash,
                  o.last > 0 ? std::to_string(o.last) : "(all)"));
  doc.paragraph(
      "A step is a change of level that persists: the series is fitted piecewise constant "
      "(L1 cost, a penalty per step, after asv), every level but the latest spans at least two "
      "runs, and a step is at least the figure's smallest step: ok rate 0.5 percentage points, "
      "worst error and worst violation a factor of 10 (values below the method's tolerance / "
      "100 count as that floor), median time a factor of 2 (times below 100 µs count as 100 µs), "
      "the mutation score (recorded by `history figure`) 0.5 percentage points, a hunt's best "
      "badness 1 (a factor of 10 in its size; below -2 alike) — "
      "more where the series is noisier. "
      "One noisy night in the middle is never a step; a change at the latest run is a tentative "
      "step until the next run confirms it.");
  runs_table(doc, t);
  steps_table(doc, t);
  for (const auto& rule : history::figure_rules()) figure_section(doc, plotter, t, rule);
  return doc;
}

}  // namespace

TrendOutcome write_trend(const TrendOptions& options) {
  history::HistoryStore store(options.db);
  const Trend t = history::build_trend(store, options.grid_hash, options.last);
  TrendOutcome outcome;
  outcome.latest_regressions = t.latest_regressions;
  outcome.verdict = verdict_of(t);
  Plotter plotter;
  const Document doc = trend_document(t, options, plotter, outcome.verdict);
  outcome.plots_written = plotter.available() && plotter.problem().empty();
  outcome.plot_problem = plotter.problem();
  make_output_directory(options.out_dir);
  write_text_atomically(options.out_dir + "/trend.md", to_markdown(doc));
  write_text_atomically(options.out_dir + "/trend.html", to_html(doc));
  for (const char* f : {"trend.md", "trend.html"})
    outcome.files.push_back(options.out_dir + "/" + f);
  return outcome;
}

}  // namespace arcverify::reports

// index.html and series/GRID.html: every series with its latest state; one series' trend.
#include <fmt/format.h>

#include "site_pages.hpp"
#include "sparkline.hpp"
#include "trend_plot.hpp"

namespace arcverify::reports {
namespace {

std::string methods_of(const history::Trend& t) {
  std::string out;
  for (const auto& m : t.methods) out += (out.empty() ? "" : ", ") + m;
  return out;
}

const SiteRegression* last_regression(const std::vector<SiteRegression>& all,
                                      const std::string& grid_hash) {
  const SiteRegression* last = nullptr;
  for (const auto& r : all)
    if (r.grid_hash == grid_hash && (!last || r.run > last->run)) last = &r;
  return last;
}

}  // namespace

Document index_document(const std::vector<SiteSeries>& series,
                        const std::vector<SiteRegression>& regressions) {
  Document doc;
  doc.title = "arcverify nights";
  doc.html_name = "index.html";
  doc.paragraph(fmt::format(
      "{} series. A series is one grid hash; its verdict is its trend's at its latest run (a "
      "regression step starts there, or none does). The feed of regressions is regressions.xml "
      "(Atom); everything shown here is in index.json.",
      series.size()));
  Table table{{"grid", "hash", "methods", "runs", "first night", "last night", "latest verdict",
               "last regression"},
              {}};
  for (const auto& s : series) {
    const auto& t = s.trend;
    const SiteRegression* r = last_regression(regressions, t.grid_hash);
    table.rows.push_back(
        {t.runs.back().grid_source, t.grid_hash, methods_of(t), std::to_string(t.runs.size()),
         t.runs.front().started, t.runs.back().started, series_verdict(t),
         r ? fmt::format("{} {} at run {} ({})", r->method, r->figure, r->run_id, r->started)
           : "none"});
    table.links.push_back({series_page(t.grid_hash), series_page(t.grid_hash), "", "", "",
                           run_page(t.runs.back().id), run_page(t.runs.back().id),
                           r ? run_page(r->run_id) : ""});
  }
  doc.table(Table{{"for other tools", "file"},
                  {{"the regressions as an Atom feed", "regressions.xml"},
                   {"everything these pages show, as JSON", "index.json"}},
                  {},
                  {{"", "regressions.xml"}, {"", "index.json"}}});
  doc.heading("Series");
  doc.table(std::move(table));
  for (const auto& s : series) {
    const auto& t = s.trend;
    doc.heading(t.runs.back().grid_source + " (" + t.grid_hash + ")", 3);
    const std::string svg = sparklines(t);
    doc.plot({"spark-" + file_word(t.grid_hash), "Key figures over all runs",
              is_hunt_series(t)
                  ? "best badness of the hunt (> 0: a flag): a line per method, oldest left."
                  : "ok rate, worst error (log), median time (log): a line per method, oldest "
                    "left.",
              svg});
  }
  return doc;
}

Document series_document(const SiteSeries& s, Plotter& plotter) {
  const auto& t = s.trend;
  Document doc;
  doc.title = "arcverify series " + t.grid_hash;
  doc.html_name = series_page(t.grid_hash);
  doc.paragraph("**" + series_verdict(t) + "**");
  Table index{{"site"}, {{"index"}}, {}, {{"../index.html"}}};
  doc.table(std::move(index));
  Table runs{{"#", "run", "started", "revision", "verdict", "new flags", "against previous"}, {}};
  for (std::size_t i = 0; i < t.runs.size(); ++i) {
    const auto& r = t.runs[i];
    runs.rows.push_back({std::to_string(i + 1), std::to_string(r.id), r.started, r.revision,
                         r.verdict, std::to_string(r.new_flags), i == 0 ? "" : "compare"});
    const std::string cmp = i == 0 ? "" : "../" + compare_page(t.runs[i - 1].id, r.id);
    runs.links.push_back({"", "../" + run_page(r.id), "", "", "", "", cmp});
  }
  doc.heading("Runs");
  doc.table(std::move(runs));
  Table steps{{"method", "figure", "at run", "before", "after", "kind"}, {}};
  for (const auto& series : t.series) {
    for (const auto& step : series.steps) {
      steps.rows.push_back(
          {series.method, history::rule_of(series.figure).name, std::to_string(t.runs[step.run].id),
           figure_text(series.figure, step.before), figure_text(series.figure, step.after),
           std::string(step.regression ? "regression" : "improvement") +
               (step.tentative ? " (tentative)" : "")});
      steps.links.push_back({"", "", "../" + run_page(t.runs[step.run].id)});
    }
  }
  doc.heading("Steps");
  if (steps.rows.empty())
    doc.paragraph("No step: every figure stayed at its level.");
  else
    doc.table(std::move(steps));
  for (const auto& rule : history::figure_rules()) {
    if (auto p = trend_plot(plotter, t, rule.figure)) {
      doc.heading(rule.label);
      doc.plot(std::move(*p));
    }
  }
  return doc;
}

}  // namespace arcverify::reports

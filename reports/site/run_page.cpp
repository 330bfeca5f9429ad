// runs/ID.html: one stored run — figures, flags new and known with their reproduce commands,
// library versions and environment, its report, and links to its comparisons.
#include <fmt/format.h>

#include <map>
#include <tuple>

#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

// New flags listed one by one up to this many, then counted: a broken night's page stays small.
constexpr std::size_t listed_new_flags = 200;

void figures_table(Document& doc, const history::RunDetail& d) {
  Table t{{"method", "results", "ok", "ok rate", "worst error", "worst violation", "median time",
           "new flags", "known flags"},
          {}};
  for (const auto& m : d.methods) {
    using history::Figure;
    t.rows.push_back(
        {m.method, std::to_string(m.results), std::to_string(m.ok),
         figure_text(Figure::ok_rate, history::figure_value(m, Figure::ok_rate)),
         figure_text(Figure::worst_error, history::figure_value(m, Figure::worst_error)),
         figure_text(Figure::worst_violation, history::figure_value(m, Figure::worst_violation)),
         figure_text(Figure::median_time, m.median_time_s), std::to_string(m.new_flags),
         std::to_string(m.known_flags)});
  }
  for (const auto& [name, value] : d.figures)
    t.rows.push_back({"(run) " + name, "", "", fmt::format("{:.2f} %", 100 * value)});
  doc.heading("Figures");
  doc.table(std::move(t));
}

std::string reproduce_of(const Summary::Flag& f) {
  return f.reproduce && f.reproduce->command ? *f.reproduce->command
                                             : "(no single solve reproduces it)";
}

void flags_sections(Document& doc, const Summary& s) {
  Table fresh{{"case", "method", "kind", "size", "tolerance", "reproduce"}, {}};
  std::size_t more = 0;
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<long long, std::string>>
      known;
  for (const auto& f : s.flags) {
    if (f.known) {
      auto& k = known[{f.method, f.kind, f.finding}];
      if (k.first++ == 0) k.second = reproduce_of(f);
    } else if (fresh.rows.size() < listed_new_flags) {
      fresh.rows.push_back({f.case_id, f.method, f.kind, fmt::format("{:.3g}", f.size),
                            fmt::format("{:.3g}", f.tolerance), reproduce_of(f)});
    } else {
      ++more;
    }
  }
  doc.heading("New flags");
  if (fresh.rows.empty())
    doc.paragraph("None.");
  else
    doc.table(std::move(fresh));
  if (more > 0)
    doc.paragraph(fmt::format("And {} more new flags (the run's report lists them).", more));
  Table k{{"method", "kind", "known finding", "count", "reproduce (one of them)"}, {}};
  for (const auto& [key, v] : known)
    k.rows.push_back(
        {std::get<0>(key), std::get<1>(key), std::get<2>(key), std::to_string(v.first), v.second});
  doc.heading("Known flags");
  if (k.rows.empty())
    doc.paragraph("None.");
  else
    doc.table(std::move(k));
}

void versions_section(Document& doc, const history::RunRecord& r, const Summary& s) {
  Table v{{"library", "version"}, {}};
  for (const auto& [library, version] : r.versions) v.rows.push_back({library, version});
  doc.heading("Library versions");
  doc.table(std::move(v));
  const Manifest& m = s.manifest;
  Table e{{"field", "value"},
          {{"host", m.host},
           {"jobs", std::to_string(m.jobs)},
           {"case timeout", fmt::format("{} s", m.case_timeout_s)},
           {"started", r.started},
           {"finished", r.finished},
           {"directory", r.run_dir},
           {"command", m.command}}};
  doc.heading("Environment");
  doc.table(std::move(e));
}

}  // namespace

Document run_document(const SiteSeries& series, std::size_t i, bool has_report) {
  const auto& r = series.trend.runs[i];
  Document doc;
  doc.title = fmt::format("arcverify run {}", r.id);
  doc.html_name = run_page(r.id);
  doc.paragraph("**" + r.verdict + "**");
  Table links{{"link", "to"}, {}};
  const auto link = [&](const std::string& what, const std::string& to, const std::string& href) {
    links.rows.push_back({what, to});
    links.links.push_back({"", "../" + href});
  };
  link("series", series.trend.grid_hash, series_page(r.grid_hash));
  if (has_report) link("the run's report", "report.html", run_report_copy(r.id));
  const auto& runs = series.trend.runs;
  if (i > 0)
    link("compare with the previous run", std::to_string(runs[i - 1].id),
         compare_page(runs[i - 1].id, r.id));
  if (i > 1)
    link("compare with the series' first run", std::to_string(runs[0].id),
         compare_page(runs[0].id, r.id));
  link("site", "index", "index.html");
  doc.table(std::move(links));
  doc.paragraph(fmt::format("Grid `{}` (`{}`), {} cases, {} results; revision `{}`.", r.grid_source,
                            r.grid_hash, r.cases, r.results, r.revision));
  if (!hunt_sections(doc, series, i)) figures_table(doc, series.details[i]);
  flags_sections(doc, series.summaries[i]);
  versions_section(doc, r, series.summaries[i]);
  return doc;
}

}  // namespace arcverify::reports

// compare/A-B.html: `history compare` as a page of the site.
#include <fmt/format.h>

#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

void flags_table(Document& doc, const std::string& title,
                 const std::vector<history::FlagChange>& flags) {
  doc.heading(title);
  if (flags.empty()) {
    doc.paragraph("None.");
    return;
  }
  Table t{{"method", "kind", "status", "count", "a case", "reproduce"}, {}};
  for (const auto& f : flags) {
    t.rows.push_back({f.method, f.kind, f.finding.empty() ? "new" : "known: " + f.finding,
                      std::to_string(f.count), f.case_id, f.reproduce.value_or("")});
  }
  doc.table(std::move(t));
}

void changes_table(Document& doc, const std::string& title,
                   const std::vector<history::TextChange>& changes) {
  doc.heading(title);
  if (changes.empty()) {
    doc.paragraph("None differ.");
    return;
  }
  Table t{{"name", "A", "B"}, {}};
  for (const auto& c : changes) t.rows.push_back({c.name, c.a, c.b});
  doc.table(std::move(t));
}

}  // namespace

Document compare_document(const history::RunComparison& c) {
  Document doc;
  doc.title = fmt::format("arcverify compare run {} with run {}", c.a.id, c.b.id);
  doc.html_name = compare_page(c.a.id, c.b.id);
  doc.paragraph("**" + c.verdict() + "**");
  Table runs{{"", "run", "started", "revision", "verdict"},
             {{"A", std::to_string(c.a.id), c.a.started, c.a.revision, c.a.verdict},
              {"B", std::to_string(c.b.id), c.b.started, c.b.revision, c.b.verdict},
              {"series", c.b.grid_hash, "", "", ""}},
             {},
             {{"", "../" + run_page(c.a.id)},
              {"", "../" + run_page(c.b.id)},
              {"", "../" + series_page(c.b.grid_hash)}}};
  doc.table(std::move(runs));
  flags_table(doc, "Flags that appeared in B", c.appeared);
  flags_table(doc, "Flags that disappeared from A", c.disappeared);
  Table f{{"method", "figure", "A", "B", "change", "step"}, {}};
  for (const auto& x : c.figures) {
    f.rows.push_back({x.method, history::rule_of(x.figure).name, figure_text(x.figure, x.a),
                      figure_text(x.figure, x.b), x.change_text(),
                      x.regression ? "regression" : (x.step ? "improvement" : "–")});
  }
  doc.heading("Figures");
  doc.paragraph(
      "A step is a change of at least the figure's smallest step (the trend's rule on the pair): "
      "ok rate 0.5 percentage points, errors and violations a factor of 10, median time a factor "
      "of 2.");
  doc.table(std::move(f));
  changes_table(doc, "Library versions", c.versions);
  changes_table(doc, "Environment", c.environment);
  return doc;
}

}  // namespace arcverify::reports

#pragma once
// What the site's pages are made of (docs/design.md §7): per series (one grid hash) its trend
// over every stored run, each run's figures and summary, and the regression steps; and the names
// of the pages, relative to the site's root.
#include <string>
#include <vector>

#include "arcverify/history/run_comparison.hpp"
#include "arcverify/history/trend.hpp"
#include "arcverify/results/summary.hpp"

namespace arcverify::reports {

struct SiteSeries {
  history::Trend trend;                     // every run of the grid, oldest first
  std::vector<history::RunDetail> details;  // as trend.runs
  std::vector<Summary> summaries;           // as trend.runs
  std::vector<std::optional<Json>> hunts;   // as trend.runs: a hunt's hunt.json, else none
};

// A regression step of a series' trend: one entry of regressions.xml.
struct SiteRegression {
  std::string grid_hash, method, figure;
  std::size_t run = 0;  // index into the series' runs of the first run at the worse level
  long long run_id = 0;
  std::string started;  // that run's
  double before = 0, after = 0;
  bool tentative = false;
  std::string id() const;  // stable: the same step has the same id in every publish
};

std::vector<SiteRegression> regressions_of(const SiteSeries& s);

// New flags of one (method, kind) that a run has and its predecessor in the series had fewer of
// (`history compare`'s new flags, the rule that makes a comparison WORSE): one entry of
// regressions.xml, as a step is, since a flag with no figure to step (an active bound, an end
// velocity) or an error just past its tolerance would otherwise never reach the feed.
struct SiteNewFlags {
  std::string grid_hash, method, kind;
  long long run_id = 0, previous_id = 0;
  std::string started;                   // the run's
  long long count = 0, previous = 0;     // the new flags of (method, kind) in each run
  std::string case_id;                   // the first of them in the run's summary
  std::optional<std::string> reproduce;  // its reproduce command; none where no solve can
  std::string id() const;                // stable: urn:arcverify:new-flags:GRID:METHOD:KIND:run-ID
};

std::vector<SiteNewFlags> new_flags_of(const SiteSeries& s);

// A name made of any text for a file: letters, digits, '-' and '_' kept, every other byte "~XX".
std::string file_word(const std::string& text);
std::string series_page(const std::string& grid_hash);  // series/WORD.html
std::string run_page(long long id);                     // runs/ID.html
std::string compare_page(long long a, long long b);     // compare/A-B.html
// A run's report.html, copied into the site when --runs-root holds the run's directory.
std::string run_report_copy(long long id);  // runs/ID/report.html

}  // namespace arcverify::reports

namespace arcverify::reports {
// A figure's value as the site shows it: a share in %, a time with its unit, else 3 digits.
std::string figure_text(history::Figure figure, const std::optional<double>& value);
// The series' verdict of its latest run: the trend's (TREND OK / TREND REGRESSION).
std::string series_verdict(const history::Trend& trend);
}  // namespace arcverify::reports

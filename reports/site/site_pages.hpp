#pragma once
// The site's pages as documents (one model, rendered as HTML by document.hpp), and its feed and
// index.json (docs/design.md §7). Links are relative to the page's own folder.
#include <string>
#include <vector>

#include "document.hpp"
#include "site_model.hpp"

namespace arcverify::reports {

Document index_document(const std::vector<SiteSeries>& series,
                        const std::vector<SiteRegression>& regressions);
Document series_document(const SiteSeries& series, Plotter& plotter);
// Run `i` of `series`; `has_report`: its report.html was copied into the site.
Document run_document(const SiteSeries& series, std::size_t i, bool has_report);
Document compare_document(const history::RunComparison& c);
// The hunt's part of run `i`'s page (run_page_hunt.cpp): the hunt's settings, each method's
// evaluations and best badness, and its findings; false, adding nothing, for a sweep's run.
bool hunt_sections(Document& doc, const SiteSeries& series, std::size_t i);

// regressions.xml: Atom 1.0 (RFC 4287), one entry per regression step and per new flags of a
// (method, kind), newest first; its `updated` is the newest run's, never the time of publishing.
std::string atom_feed(const std::vector<SiteSeries>& series,
                      const std::vector<SiteRegression>& regressions,
                      const std::vector<SiteNewFlags>& new_flags);
Json site_json(const std::vector<SiteSeries>& series,
               const std::vector<SiteRegression>& regressions,
               const std::vector<SiteNewFlags>& new_flags,
               const std::vector<std::string>& compare_pages);

}  // namespace arcverify::reports

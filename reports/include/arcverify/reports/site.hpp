#pragma once
// `history publish`: the history store as a static site (docs/design.md §7), opened from file://
// or any web server, nothing fetched: index.html (every series, its latest verdict, its last
// regression, small plots of its key figures), series/GRID.html (the trend, each run a link),
// runs/ID.html (figures, flags with their reproduce commands, versions, environment, links to
// its report and to comparisons), compare/A-B.html, regressions.xml (Atom 1.0) and index.json.
#include <string>
#include <utility>
#include <vector>

namespace arcverify::reports {

struct SiteOptions {
  std::string db;         // the history store
  std::string out_dir;    // the site
  std::string runs_root;  // empty: none; else where runs' directories are found (by base name)
  std::vector<std::pair<long long, long long>> extra_compares;  // pairs (A, B) on request
};

struct SiteOutcome {
  long long series = 0, runs = 0, regressions = 0;
  long long written = 0, unchanged = 0;  // files: rewritten, or left as they were (same bytes)
  std::vector<std::string> latest_regressions;  // "GRID method figure" the latest runs start
};

// The site's marker file: what `--out` policy recognises as a site of its own.
inline constexpr const char* site_marker = "index.json";

// Writes each page whose bytes differ from the file there (a page is a function of the store
// alone, no time of publishing in it), so a re-publish after a night rewrites only what the
// night changed. Throws InvalidInput for an unusable store, an empty store or a pair not in it.
SiteOutcome publish_site(const SiteOptions& options);

}  // namespace arcverify::reports

// regressions.xml (Atom 1.0, RFC 4287) and index.json: the site for other tools.
#include <fmt/format.h>

#include <algorithm>

#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

// One entry of the feed and of index.json's "regressions": a regression step or new flags.
struct FeedEntry {
  std::string started;
  long long run_id = 0;
  std::string id, title, link, summary;
  Json json;
};

FeedEntry step_entry(const SiteRegression& r) {
  const auto figure = std::find_if(history::figure_rules().begin(), history::figure_rules().end(),
                                   [&](const auto& rule) { return r.figure == rule.name; });
  const std::string title =
      fmt::format("{} {} {}: {} → {} at run {}{}", r.grid_hash, r.method, r.figure,
                  figure_text(figure->figure, r.before), figure_text(figure->figure, r.after),
                  r.run_id, r.tentative ? " (tentative)" : "");
  return {r.started,
          r.run_id,
          r.id(),
          title,
          run_page(r.run_id),
          "Regression step of " + title,
          {{"id", r.id()},
           {"type", "step"},
           {"grid_hash", r.grid_hash},
           {"method", r.method},
           {"figure", r.figure},
           {"run", r.run_id},
           {"started", r.started},
           {"before", r.before},
           {"after", r.after},
           {"tentative", r.tentative}}};
}

FeedEntry new_flags_entry(const SiteNewFlags& n) {
  const std::string title =
      fmt::format("{} {} {}: {} new flags at run {} ({} at run {})", n.grid_hash, n.method, n.kind,
                  n.count, n.run_id, n.previous, n.previous_id);
  const std::string summary =
      fmt::format("New flags of {} {} at run {}, e.g. case {}; reproduce: {}", n.method, n.kind,
                  n.run_id, n.case_id, n.reproduce.value_or("(no single solve reproduces it)"));
  return {n.started,
          n.run_id,
          n.id(),
          title,
          compare_page(n.previous_id, n.run_id),
          summary,
          {{"id", n.id()},
           {"type", "new_flags"},
           {"grid_hash", n.grid_hash},
           {"method", n.method},
           {"kind", n.kind},
           {"run", n.run_id},
           {"previous_run", n.previous_id},
           {"started", n.started},
           {"count", n.count},
           {"previous_count", n.previous},
           {"case_id", n.case_id},
           {"reproduce", n.reproduce ? Json(*n.reproduce) : Json(nullptr)}}};
}

// Every series' regression steps and new flags, newest run first (a run's steps before its
// new flags).
std::vector<FeedEntry> feed_entries(const std::vector<SiteRegression>& regressions,
                                    const std::vector<SiteNewFlags>& new_flags) {
  std::vector<FeedEntry> out;
  for (const auto& r : regressions) out.push_back(step_entry(r));
  for (const auto& n : new_flags) out.push_back(new_flags_entry(n));
  std::stable_sort(out.begin(), out.end(), [](const FeedEntry& a, const FeedEntry& b) {
    return std::tie(a.started, a.run_id) > std::tie(b.started, b.run_id);
  });
  return out;
}

}  // namespace

std::string atom_feed(const std::vector<SiteSeries>& series,
                      const std::vector<SiteRegression>& regressions,
                      const std::vector<SiteNewFlags>& new_flags) {
  std::string updated = "1970-01-01T00:00:00Z";
  for (const auto& s : series) updated = std::max(updated, s.trend.runs.back().started);
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<feed xmlns=\"http://www.w3.org/2005/Atom\">\n"
      "<id>urn:arcverify:regressions</id>\n<title>arcverify regressions</title>\n"
      "<updated>{}</updated>\n<author><name>arcverify</name></author>\n"
      "<link rel=\"alternate\" href=\"index.html\"/>\n",
      escape_xml(updated));
  for (const auto& e : feed_entries(regressions, new_flags)) {
    out += fmt::format(
        "<entry>\n<id>{}</id>\n<title>{}</title>\n<updated>{}</updated>\n"
        "<link rel=\"alternate\" href=\"{}\"/>\n<summary>{}</summary>\n</entry>\n",
        escape_xml(e.id), escape_xml(e.title), escape_xml(e.started), escape_xml(e.link),
        escape_xml(e.summary));
  }
  return out + "</feed>\n";
}

Json site_json(const std::vector<SiteSeries>& series,
               const std::vector<SiteRegression>& regressions,
               const std::vector<SiteNewFlags>& new_flags,
               const std::vector<std::string>& compare_pages) {
  Json out = {{"tool", "arcverify"}, {"series", Json::array()}, {"regressions", Json::array()}};
  for (const auto& s : series) {
    const auto& t = s.trend;
    Json runs = Json::array();
    for (std::size_t i = 0; i < t.runs.size(); ++i) {
      const auto& r = t.runs[i];
      runs.push_back({{"id", r.id},
                      {"started", r.started},
                      {"revision", r.revision},
                      {"verdict", r.verdict},
                      {"new_flags", r.new_flags},
                      {"known_flags", r.known_flags},
                      {"page", run_page(r.id)},
                      {"summary", summary_json(s.summaries[i])}});
      if (s.hunts[i]) runs.back()["hunt"] = *s.hunts[i];
    }
    out["series"].push_back({{"grid_hash", t.grid_hash},
                             {"grid_source", t.runs.back().grid_source},
                             {"methods", t.methods},
                             {"verdict", series_verdict(t)},
                             {"latest_regressions", t.latest_regressions},
                             {"page", series_page(t.grid_hash)},
                             {"runs", runs}});
  }
  for (auto& e : feed_entries(regressions, new_flags))
    out["regressions"].push_back(std::move(e.json));
  out["compare_pages"] = compare_pages;
  return out;
}

}  // namespace arcverify::reports

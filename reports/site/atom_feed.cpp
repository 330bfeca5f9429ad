// regressions.xml (Atom 1.0, RFC 4287) and index.json: the site for other tools.
#include <fmt/format.h>

#include <algorithm>

#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

std::vector<const SiteRegression*> newest_first(const std::vector<SiteRegression>& all) {
  std::vector<const SiteRegression*> out;
  for (const auto& r : all) out.push_back(&r);
  std::stable_sort(out.begin(), out.end(), [](const SiteRegression* a, const SiteRegression* b) {
    return std::tie(a->started, a->run_id) > std::tie(b->started, b->run_id);
  });
  return out;
}

}  // namespace

std::string atom_feed(const std::vector<SiteSeries>& series,
                      const std::vector<SiteRegression>& regressions) {
  const auto entries = newest_first(regressions);
  std::string updated = "1970-01-01T00:00:00Z";
  for (const auto& s : series) updated = std::max(updated, s.trend.runs.back().started);
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<feed xmlns=\"http://www.w3.org/2005/Atom\">\n"
      "<id>urn:arcverify:regressions</id>\n<title>arcverify regressions</title>\n"
      "<updated>{}</updated>\n<author><name>arcverify</name></author>\n"
      "<link rel=\"alternate\" href=\"index.html\"/>\n",
      escape_xml(updated));
  for (const SiteRegression* r : entries) {
    const auto figure = std::find_if(history::figure_rules().begin(), history::figure_rules().end(),
                                     [&](const auto& rule) { return r->figure == rule.name; });
    const std::string title =
        fmt::format("{} {} {}: {} → {} at run {}{}", r->grid_hash, r->method, r->figure,
                    figure_text(figure->figure, r->before), figure_text(figure->figure, r->after),
                    r->run_id, r->tentative ? " (tentative)" : "");
    out += fmt::format(
        "<entry>\n<id>{}</id>\n<title>{}</title>\n<updated>{}</updated>\n"
        "<link rel=\"alternate\" href=\"{}\"/>\n<summary>{}</summary>\n</entry>\n",
        escape_xml(r->id()), escape_xml(title), escape_xml(r->started),
        escape_xml(run_page(r->run_id)), escape_xml("Regression step of " + title));
  }
  return out + "</feed>\n";
}

Json site_json(const std::vector<SiteSeries>& series,
               const std::vector<SiteRegression>& regressions,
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
  for (const SiteRegression* r : newest_first(regressions)) {
    out["regressions"].push_back({{"id", r->id()},
                                  {"grid_hash", r->grid_hash},
                                  {"method", r->method},
                                  {"figure", r->figure},
                                  {"run", r->run_id},
                                  {"started", r->started},
                                  {"before", r->before},
                                  {"after", r->after},
                                  {"tentative", r->tentative}});
  }
  out["compare_pages"] = compare_pages;
  return out;
}

}  // namespace arcverify::reports

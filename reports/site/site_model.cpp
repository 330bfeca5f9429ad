#include "site_model.hpp"

#include <fmt/format.h>

namespace arcverify::reports {

std::string SiteRegression::id() const {
  return "urn:arcverify:regression:" + file_word(grid_hash) + ":" + file_word(method) + ":" +
         figure + ":run-" + std::to_string(run_id);
}

std::vector<SiteRegression> regressions_of(const SiteSeries& s) {
  std::vector<SiteRegression> out;
  for (const auto& series : s.trend.series) {
    for (const auto& step : series.steps) {
      if (!step.regression) continue;
      const auto& run = s.trend.runs[step.run];
      out.push_back({s.trend.grid_hash, series.method, history::rule_of(series.figure).name,
                     step.run, run.id, run.started, step.before, step.after, step.tentative});
    }
  }
  return out;
}

std::string file_word(const std::string& text) {
  std::string out;
  for (const unsigned char ch : text) {
    const bool kept = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                      (ch >= '0' && ch <= '9') || ch == '-' || ch == '_';
    out += kept ? std::string(1, static_cast<char>(ch)) : fmt::format("~{:02X}", ch);
  }
  return out.empty() ? "~" : out;
}

std::string series_page(const std::string& grid_hash) {
  return "series/" + file_word(grid_hash) + ".html";
}

std::string run_page(long long id) {
  return "runs/" + std::to_string(id) + ".html";
}

std::string compare_page(long long a, long long b) {
  return "compare/" + std::to_string(a) + "-" + std::to_string(b) + ".html";
}

std::string run_report_copy(long long id) {
  return "runs/" + std::to_string(id) + "/report.html";
}

}  // namespace arcverify::reports

#include "text_format.hpp"

namespace arcverify::reports {

std::string figure_text(history::Figure figure, const std::optional<double>& value) {
  if (!value) return "–";
  if (figure == history::Figure::ok_rate || figure == history::Figure::mutation_score)
    return fmt::format("{:.2f} %", 100 * *value);
  if (figure == history::Figure::median_time) return seconds(*value);
  return fmt::format("{:.3g}", *value);
}

std::string series_verdict(const history::Trend& t) {
  if (t.latest_regressions.empty()) return "TREND OK: the latest run starts no regression step";
  std::string what;
  for (const auto& r : t.latest_regressions) what += (what.empty() ? "" : ", ") + r;
  return "TREND REGRESSION: the latest run starts a step: " + what;
}

}  // namespace arcverify::reports

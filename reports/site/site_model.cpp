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

std::string SiteNewFlags::id() const {
  return "urn:arcverify:new-flags:" + file_word(grid_hash) + ":" + file_word(method) + ":" +
         file_word(kind) + ":run-" + std::to_string(run_id);
}

namespace {

// The new (not known) flags of (method, kind) in `s`, with the first of them.
SiteNewFlags count_new(const Summary& s, const std::string& method, const std::string& kind) {
  SiteNewFlags out;
  for (const auto& f : s.flags) {
    if (f.known || f.method != method || f.kind != kind) continue;
    if (out.count++ == 0) {
      out.case_id = f.case_id;
      if (f.reproduce) out.reproduce = f.reproduce->command;
    }
  }
  return out;
}

}  // namespace

std::vector<SiteNewFlags> new_flags_of(const SiteSeries& s) {
  std::vector<SiteNewFlags> out;
  for (std::size_t i = 1; i < s.trend.runs.size(); ++i) {
    const auto c =
        history::compare_runs(s.details[i - 1], s.summaries[i - 1], s.details[i], s.summaries[i]);
    for (const auto& group : c.new_flags) {
      const auto space = group.find(' ');
      const std::string method = group.substr(0, space), kind = group.substr(space + 1);
      SiteNewFlags n = count_new(s.summaries[i], method, kind);
      n.grid_hash = s.trend.grid_hash;
      n.method = method;
      n.kind = kind;
      n.run_id = s.trend.runs[i].id;
      n.previous_id = s.trend.runs[i - 1].id;
      n.started = s.trend.runs[i].started;
      n.previous = count_new(s.summaries[i - 1], n.method, n.kind).count;
      out.push_back(std::move(n));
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

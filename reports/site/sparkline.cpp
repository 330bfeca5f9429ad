#include "sparkline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "document.hpp"

namespace arcverify::reports {
namespace {

constexpr int panel_width = 200, panel_height = 48, margin = 4, title_height = 12;
// A log panel cannot show 0 or a feasible (negative) violation: drawn at this floor.
constexpr double log_floor = 1e-17;
const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

double scaled(const history::FigureRule& rule, double v) {
  return rule.log_scale ? std::log10(std::max(v, log_floor)) : v;
}

std::string panel(const history::Trend& t, const history::FigureRule& rule, int x0) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : t.series)
    if (s.figure == rule.figure)
      for (const auto& v : s.values)
        if (v) lo = std::min(lo, scaled(rule, *v)), hi = std::max(hi, scaled(rule, *v));
  std::string out = fmt::format(
      "<g transform=\"translate({},0)\"><text x=\"0\" y=\"10\" font-size=\"10\">{}</text>"
      "<rect x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#ccc\"/>",
      x0, escape_xml(rule.name), title_height, panel_width, panel_height);
  if (!(lo <= hi)) return out + "</g>";
  const double span = hi > lo ? hi - lo : 1.0;
  const double n = std::max<double>(1.0, static_cast<double>(t.runs.size()) - 1);
  std::size_t line = 0;
  for (const auto& s : t.series) {
    if (s.figure != rule.figure) continue;
    std::string points;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!s.values[i]) continue;
      const double x = margin + (panel_width - 2 * margin) * static_cast<double>(i) / n;
      const double y = title_height + panel_height - margin -
                       (panel_height - 2 * margin) * (scaled(rule, *s.values[i]) - lo) / span;
      points += fmt::format("{:.1f},{:.1f} ", x, y);
    }
    out += fmt::format(
        "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"{}\" points=\"{}\"><title>{}"
        "</title></polyline>",
        colours[line++ % std::size(colours)], points, escape_xml(s.method));
  }
  return out + "</g>";
}

}  // namespace

const std::vector<history::Figure>& key_figures() {
  static const std::vector<history::Figure> figures = {
      history::Figure::ok_rate, history::Figure::worst_error, history::Figure::median_time};
  return figures;
}

bool is_hunt_series(const history::Trend& trend) {
  return std::any_of(trend.series.begin(), trend.series.end(), [](const history::TrendSeries& s) {
    return s.figure == history::Figure::best_badness;
  });
}

std::string sparklines(const history::Trend& trend) {
  std::string panels;
  int x = 0;
  // A hunt's series has no ok tally, errors or times: its key figure is its best badness.
  static const std::vector<history::Figure> hunt_figures = {history::Figure::best_badness};
  for (const auto f : is_hunt_series(trend) ? hunt_figures : key_figures()) {
    panels += panel(trend, history::rule_of(f), x);
    x += panel_width + 3 * margin;
  }
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\">{}"
      "</svg>",
      x, title_height + panel_height + 1, panels);
}

}  // namespace arcverify::reports

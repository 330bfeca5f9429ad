#include "trend_plot.hpp"

#include <algorithm>
#include <sstream>

namespace arcverify::reports {
namespace {

// A log axis cannot show 0 or a negative violation (a feasible margin): drawn at this floor.
constexpr double log_axis_floor = 1e-17;
// More x labels than this and every k-th is drawn.
constexpr std::size_t max_axis_labels = 16;

std::string axis(const history::Trend& t) {
  std::ostringstream s;
  const std::size_t every = (t.runs.size() + max_axis_labels - 1) / max_axis_labels;
  s << "set xtics noenhanced rotate by -40 font ',9' (";
  for (std::size_t i = 0; i < t.runs.size(); i += every) {
    s << (i ? ", " : "") << gnuplot_quote(run_label(t.runs[i])) << ' ' << i + 1;
  }
  s << ")\nset xrange [0.5:" << t.runs.size() + 0.5 << "]\n";
  for (const auto& c : t.version_changes) {
    const double x = static_cast<double>(c.run) + 0.5;
    s << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead dt 2 lc 'gray40'\n"
      << "set label " << gnuplot_quote(c.library + " " + c.before + " -> " + c.after) << " at " << x
      << ", graph 0.98 rotate by 90 right noenhanced font ',8' tc 'gray30'\n";
  }
  return s.str();
}

double drawn(const history::FigureRule& rule, double v) {
  return rule.log_scale ? std::max(v, log_axis_floor) : v;
}

}  // namespace

std::string run_label(const history::RunRecord& run) {
  const std::string date = run.started.size() >= 10 ? run.started.substr(5, 5) : run.started;
  return date + " " + run.revision.substr(0, 7);
}

std::optional<Plot> trend_plot(Plotter& plotter, const history::Trend& t, history::Figure f) {
  const history::FigureRule& rule = history::rule_of(f);
  std::ostringstream script, data, marks[2];
  std::ostringstream plot;
  bool any = false;
  for (const auto& s : t.series) {
    if (s.figure != f) continue;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (s.values[i])
        data << i + 1 << ' ' << drawn(rule, *s.values[i]) << '\n';
      else
        data << '\n';  // a gap in the line
      any = any || s.values[i].has_value();
    }
    data << "e\n";
    plot << (plot.tellp() > 0 ? ", " : "") << "'-' u 1:2 w lp pt 7 ps 0.6 t "
         << gnuplot_quote(s.method);
    for (const auto& step : s.steps)
      marks[step.regression ? 0 : 1] << step.run + 1 << ' ' << drawn(rule, step.after) << '\n';
  }
  if (!any) return std::nullopt;
  const char* mark_titles[2] = {"regression step", "improvement step"};
  const char* mark_colours[2] = {"red", "dark-green"};
  for (int k = 0; k < 2; ++k) {
    if (marks[k].tellp() == 0) continue;
    plot << ", '-' u 1:2 w p pt 6 ps 2.2 lw 2 lc '" << mark_colours[k] << "' t '" << mark_titles[k]
         << "'";
    data << marks[k].str() << "e\n";
  }
  script << axis(t) << "set grid\nset key outside right noenhanced\nset ylabel "
         << gnuplot_quote(rule.label) << " noenhanced\n"
         << (rule.log_scale ? "set logscale y\nset format y '10^{%L}'\n" : "") << "plot "
         << plot.str() << "\n"
         << data.str();
  auto svg = plotter.render(script.str(), 960, 420);
  if (!svg) return std::nullopt;
  return Plot{std::string("trend-") + rule.name, rule.label,
              "One point per stored run of this grid, oldest left; circles mark steps (a "
              "change that persists beyond the noise), dashed lines library-version changes." +
                  std::string(rule.log_scale ? " Values at or below 1e-17 are drawn there." : ""),
              *svg};
}

}  // namespace arcverify::reports

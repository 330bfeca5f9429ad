#include "arcverify/history/trend.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "arcverify/history/step_detection.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify::history {
namespace {

// Below this an error or a violation is rounding, whatever the tolerance says.
constexpr double rounding_floor = 1e-16;
// Judged against the tolerance / this (the baseline diff's error_floor_tolerance_divisor).
constexpr double tolerance_floor_divisor = 100.0;
// Median times below this count as this [s]: at that scale a sweep's per-case timing is the
// timer's and the scheduler's noise (Google Benchmark measures those methods, not the night).
constexpr double time_floor_s = 1e-4;
// Best badness below this is alike: a size under a hundredth of its tolerance, the errors' floor.
constexpr double badness_floor = -2.0;

}  // namespace

std::optional<double> figure_value(const MethodFigures& m, Figure f) {
  switch (f) {
    case Figure::ok_rate:
      if (m.results == 0) return std::nullopt;
      return static_cast<double>(m.ok) / static_cast<double>(m.results);
    // Over no ok result a figure is none: a run stored before summary.json wrote null there
    // may say 0.
    case Figure::worst_error:
      return m.ok > 0 ? m.worst_error : std::nullopt;
    case Figure::worst_violation:
      return m.ok > 0 ? m.worst_violation : std::nullopt;
    case Figure::median_time:
      return m.median_time_s;
    case Figure::mutation_score:
      return std::nullopt;  // a run figure: run_figure_value
    case Figure::best_badness:
      return m.best_badness;
  }
  return std::nullopt;
}

namespace {

std::optional<double> run_figure_value(const RunDetail& d, const FigureRule& rule) {
  const auto it = d.figures.find(rule.name);
  return it == d.figures.end() ? std::nullopt : std::optional<double>(it->second);
}

}  // namespace

double floor_of(const MethodFigures& m, Figure f) {
  if (f == Figure::median_time) return time_floor_s;
  if (f == Figure::best_badness) return badness_floor;
  const auto tol = f == Figure::worst_error ? m.tolerance_s_max : m.tolerance_feasibility;
  return std::max(rounding_floor, tol.value_or(0.0) / tolerance_floor_divisor);
}

double to_scale(const FigureRule& rule, double v, double floor) {
  // A badness is a logarithm already: floored on its own scale.
  if (!rule.log_scale) return rule.of_hunt ? std::max(v, floor) : v;
  return std::log10(std::max(v, floor));
}

double run_figure_floor() {
  return rounding_floor;
}

namespace {

double from_scale(const FigureRule& rule, double y) {
  return rule.log_scale ? std::pow(10.0, y) : y;
}

void find_steps(TrendSeries& s, const std::vector<double>& floors) {
  const FigureRule& rule = rule_of(s.figure);
  std::vector<double> y;
  std::vector<std::size_t> run_of;
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    if (!s.values[i]) continue;
    y.push_back(to_scale(rule, *s.values[i], floors[i]));
    run_of.push_back(i);
  }
  const auto segments = fit_segments(y, {rule.min_step});
  for (std::size_t k = 1; k < segments.size(); ++k) {
    const double before = segments[k - 1].level, after = segments[k].level;
    TrendStep step;
    step.run = run_of[segments[k].first];
    step.before = from_scale(rule, before);
    step.after = from_scale(rule, after);
    step.regression = rule.higher_is_worse ? after > before : after < before;
    step.tentative = segments[k].first == y.size() - 1;
    s.steps.push_back(step);
  }
}

std::vector<VersionChange> version_changes(const std::vector<RunRecord>& runs) {
  std::vector<VersionChange> out;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    for (const auto& [library, now] : runs[i].versions) {
      if (library == "git_revision" || library == "arcverify") continue;  // the axis shows them
      const auto before = runs[i - 1].versions.find(library);
      const std::string was = before == runs[i - 1].versions.end() ? "-" : before->second;
      if (was != now) out.push_back({i, library, was, now});
    }
  }
  return out;
}

// A run figure's series: present only where the run recorded it.
void add_run_series(Trend& t, const std::vector<RunDetail>& details, const FigureRule& rule) {
  TrendSeries s{run_series_label, rule.figure, {}, {}};
  for (const auto& d : details) s.values.push_back(run_figure_value(d, rule));
  if (std::none_of(s.values.begin(), s.values.end(), [](auto v) { return v.has_value(); })) return;
  find_steps(s, std::vector<double>(s.values.size(), rounding_floor));
  for (const auto& step : s.steps)
    if (step.regression && step.run + 1 == t.runs.size())
      t.latest_regressions.push_back(std::string(run_series_label) + " " + rule.name);
  t.series.push_back(std::move(s));
}

}  // namespace

const std::vector<FigureRule>& figure_rules() {
  static const std::vector<FigureRule> rules = {
      {Figure::ok_rate, "ok_rate", "ok share of the method's results", false, false, 0.005, false,
       false},
      {Figure::worst_error, "worst_error", "worst relative s_max error", true, true, 1.0, false,
       false},
      {Figure::worst_violation, "worst_violation", "worst max |a|/Phi - 1", true, true, 1.0, false,
       false},
      {Figure::median_time, "median_time_s", "median time per case [s]", true, true,
       std::log10(2.0), false, false},
      {Figure::mutation_score, "mutation_score", "mutation score (caught of killable mutants)",
       false, false, 0.005, true, false},
      {Figure::best_badness, "best_badness", "best badness of the hunt (> 0: a flag)", false, true,
       1.0, false, true},
  };
  return rules;
}

std::vector<std::string> run_figure_names() {
  std::vector<std::string> names;
  for (const auto& r : figure_rules())
    if (r.of_run) names.emplace_back(r.name);
  return names;
}

const FigureRule& rule_of(Figure f) {
  for (const auto& r : figure_rules())
    if (r.figure == f) return r;
  return figure_rules().front();
}

Trend build_trend(HistoryStore& store, const std::string& grid_hash, int last) {
  Trend t;
  t.grid_hash = grid_hash;
  if (t.grid_hash.empty()) t.grid_hash = store.detail(store.latest_id()).run.grid_hash;
  t.runs = store.runs(t.grid_hash, last);
  if (t.runs.empty())
    throw InvalidInput("--grid-hash " + t.grid_hash + ": no stored run of that grid");
  t.other_grid_runs = static_cast<long long>(store.runs().size()) -
                      static_cast<long long>(store.runs(t.grid_hash).size());
  std::vector<RunDetail> details;
  for (const auto& r : t.runs) details.push_back(store.detail(r.id));
  for (const auto& d : details)
    for (const auto& m : d.methods)
      if (std::find(t.methods.begin(), t.methods.end(), m.method) == t.methods.end())
        t.methods.push_back(m.method);
  for (const auto& rule : figure_rules()) {
    if (rule.of_run) {
      add_run_series(t, details, rule);
      continue;
    }
    for (const auto& method : t.methods) {
      TrendSeries s{method, rule.figure, {}, {}};
      std::vector<double> floors;
      for (const auto& d : details) {
        const auto m = std::find_if(d.methods.begin(), d.methods.end(),
                                    [&](const MethodFigures& x) { return x.method == method; });
        s.values.push_back(m == d.methods.end() ? std::nullopt : figure_value(*m, rule.figure));
        floors.push_back(m == d.methods.end() ? rounding_floor : floor_of(*m, rule.figure));
      }
      if (rule.of_hunt &&
          std::none_of(s.values.begin(), s.values.end(), [](auto v) { return v.has_value(); }))
        continue;
      find_steps(s, floors);
      for (const auto& step : s.steps)
        if (step.regression && step.run + 1 == t.runs.size())
          t.latest_regressions.push_back(method + " " + rule.name);
      t.series.push_back(std::move(s));
    }
  }
  t.version_changes = version_changes(t.runs);
  return t;
}

}  // namespace arcverify::history

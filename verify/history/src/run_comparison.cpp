#include "arcverify/history/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "arcverify/solver/problem.hpp"

namespace arcverify::history {
namespace {

using FlagKey = std::tuple<std::string, std::string, std::string>;  // method, kind, finding

// B's flags grouped as the store counts them (a flag past its finding's bound is new).
std::map<FlagKey, FlagChange> flag_groups(const Summary& s) {
  std::map<FlagKey, FlagChange> out;
  for (const auto& f : s.flags) {
    const std::string finding = f.known ? f.finding : "";
    auto [it, fresh] = out.try_emplace({f.method, f.kind, finding});
    if (fresh)
      it->second = {f.method, f.kind,    finding,
                    0,        f.case_id, f.reproduce ? f.reproduce->command : std::nullopt};
    ++it->second.count;
  }
  return out;
}

void compare_flags(RunComparison& c, const Summary& a, const Summary& b) {
  const auto before = flag_groups(a), after = flag_groups(b);
  for (const auto& [key, g] : after) {
    const auto was = before.find(key);
    if (was == before.end()) c.appeared.push_back(g);
    const long long had = was == before.end() ? 0 : was->second.count;
    if (g.finding.empty() && g.count > had) c.new_flags.push_back(g.method + " " + g.kind);
  }
  for (const auto& [key, g] : before)
    if (!after.count(key)) c.disappeared.push_back(g);
}

// The step rule on two points: their distance on the figure's scale, floors taken from B's
// method (or A's where B has none), at least the figure's smallest step.
void judge(FigureChange& f, double floor_a, double floor_b) {
  if (!f.a || !f.b) return;
  const FigureRule& rule = rule_of(f.figure);
  const double ya = to_scale(rule, *f.a, floor_a), yb = to_scale(rule, *f.b, floor_b);
  // A relative margin: a change of exactly the smallest step is one, whatever the rounding.
  f.step = std::abs(yb - ya) >= rule.min_step * (1 - 1e-9);
  f.regression = f.step && (rule.higher_is_worse ? yb > ya : yb < ya);
}

const MethodFigures* method_in(const RunDetail& d, const std::string& method) {
  for (const auto& m : d.methods)
    if (m.method == method) return &m;
  return nullptr;
}

void compare_figures(RunComparison& c, const RunDetail& a, const RunDetail& b) {
  std::vector<std::string> methods;
  for (const auto* d : {&b, &a})
    for (const auto& m : d->methods)
      if (std::find(methods.begin(), methods.end(), m.method) == methods.end())
        methods.push_back(m.method);
  for (const auto& rule : figure_rules()) {
    if (rule.of_run) {
      FigureChange f{run_series_label, rule.figure, {}, {}};
      if (auto it = a.figures.find(rule.name); it != a.figures.end()) f.a = it->second;
      if (auto it = b.figures.find(rule.name); it != b.figures.end()) f.b = it->second;
      if (!f.a && !f.b) continue;
      judge(f, run_figure_floor(), run_figure_floor());
      c.figures.push_back(f);
      continue;
    }
    for (const auto& method : methods) {
      const MethodFigures *ma = method_in(a, method), *mb = method_in(b, method);
      FigureChange f{method, rule.figure, {}, {}};
      if (ma) f.a = figure_value(*ma, rule.figure);
      if (mb) f.b = figure_value(*mb, rule.figure);
      if (rule.of_hunt && !f.a && !f.b) continue;
      const MethodFigures& floors = mb ? *mb : *ma;
      judge(f, floor_of(ma ? *ma : floors, rule.figure), floor_of(floors, rule.figure));
      c.figures.push_back(f);
    }
  }
  std::stable_sort(c.figures.begin(), c.figures.end(),
                   [&](const FigureChange& x, const FigureChange& y) {
                     auto rank = [&](const std::string& m) {
                       return std::find(methods.begin(), methods.end(), m) - methods.begin();
                     };
                     return rank(x.method) < rank(y.method);
                   });
  for (const auto& f : c.figures)
    if (f.regression) c.regressions.push_back(f.method + " " + rule_of(f.figure).name);
}

std::vector<TextChange> differences(const std::map<std::string, std::string>& a,
                                    const std::map<std::string, std::string>& b) {
  std::map<std::string, std::pair<std::string, std::string>> all;
  for (const auto& [k, v] : a) all[k] = {v, "-"};
  for (const auto& [k, v] : b) {
    auto [it, fresh] = all.try_emplace(k, std::pair<std::string, std::string>{"-", v});
    if (!fresh) it->second.second = v;
  }
  std::vector<TextChange> out;
  for (const auto& [k, v] : all)
    if (v.first != v.second) out.push_back({k, v.first, v.second});
  return out;
}

std::map<std::string, std::string> environment_of(const Manifest& m) {
  return {{"host", m.host},
          {"jobs", std::to_string(m.jobs)},
          {"case_timeout_s", Json(m.case_timeout_s).dump()},
          {"command", m.command}};
}

}  // namespace

std::optional<double> FigureChange::change() const {
  if (!a || !b) return std::nullopt;
  if (!rule_of(figure).log_scale) return *b - *a;
  if (!(*a > 0 && *b > 0)) return std::nullopt;
  return *b / *a;
}

std::string FigureChange::change_text() const {
  const auto c = change();
  if (!c) return "-";
  char buf[48];
  if (rule_of(figure).log_scale)
    std::snprintf(buf, sizeof buf, "x%.3g", *c);
  else if (rule_of(figure).of_hunt)
    std::snprintf(buf, sizeof buf, "%+.3g", *c);  // a badness: B - A in its own units
  else
    std::snprintf(buf, sizeof buf, "%+.2f pp", 100 * *c);
  return buf;
}

std::string RunComparison::verdict() const {
  const std::string pair =
      "run " + std::to_string(b.id) + " against run " + std::to_string(a.id) + ": ";
  if (worse()) {
    const auto join = [](const std::vector<std::string>& v) {
      std::string out;
      for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
      return out;
    };
    std::string what = new_flags.empty() ? "" : "new flags " + join(new_flags);
    if (!regressions.empty())
      what += (what.empty() ? "" : "; ") + ("regression " + join(regressions));
    return "COMPARE WORSE: " + pair + what;
  }
  const bool steps = std::any_of(figures.begin(), figures.end(), [](auto& f) { return f.step; });
  if (appeared.empty() && disappeared.empty() && !steps && versions.empty())
    return "COMPARE SAME: " + pair + "no flag, step or library version changed";
  return "COMPARE OK: " + pair + "no new flag and no regression step";
}

long long resolve_run(HistoryStore& store, const std::string& text) {
  const auto bad = [&] {
    return InvalidInput("run '" + text + "': must be a run id (history list), latest or latest~N");
  };
  const auto number = [&](const std::string& digits) {
    if (digits.empty() || digits.size() > 12 ||
        !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
      throw bad();
    return std::stoll(digits);
  };
  if (text.rfind("latest", 0) != 0) {
    const long long id = number(text);
    if (id < 1) throw bad();
    return id;
  }
  long long back = 0;
  if (text.size() > 6) {
    if (text[6] != '~') throw bad();
    back = number(text.substr(7));
  }
  const long long latest = store.latest_id();
  const auto series = store.runs(store.detail(latest).run.grid_hash);
  if (back >= static_cast<long long>(series.size())) {
    throw InvalidInput("run '" + text + "': the latest run's grid has " +
                       std::to_string(series.size()) + " runs, so at most latest~" +
                       std::to_string(series.size() - 1));
  }
  return series[series.size() - 1 - static_cast<std::size_t>(back)].id;
}

RunComparison compare_runs(HistoryStore& store, long long a, long long b) {
  const RunDetail da = store.detail(a), db = store.detail(b);
  if (da.run.grid_hash != db.run.grid_hash) {
    throw InvalidInput("runs " + std::to_string(a) + " and " + std::to_string(b) +
                       " are of different grids (" + da.run.grid_hash + ", " + db.run.grid_hash +
                       "): compare two runs of one series");
  }
  return compare_runs(da, summary_from_json(store.summary(a), "run " + std::to_string(a)), db,
                      summary_from_json(store.summary(b), "run " + std::to_string(b)));
}

RunComparison compare_runs(const RunDetail& da, const Summary& sa, const RunDetail& db,
                           const Summary& sb) {
  RunComparison c;
  c.a = da.run;
  c.b = db.run;
  compare_flags(c, sa, sb);
  compare_figures(c, da, db);
  c.versions = differences(da.run.versions, db.run.versions);
  c.environment = differences(environment_of(sa.manifest), environment_of(sb.manifest));
  return c;
}

namespace {

Json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? Json(*v) : Json(nullptr);
}

Json run_json(const RunRecord& r) {
  return {{"id", r.id},          {"started", r.started}, {"revision", r.revision},
          {"host", r.host},      {"verdict", r.verdict}, {"new_flags", r.new_flags},
          {"run_dir", r.run_dir}};
}

Json flags_json(const std::vector<FlagChange>& flags) {
  Json out = Json::array();
  for (const auto& f : flags) {
    out.push_back({{"method", f.method},
                   {"kind", f.kind},
                   {"finding", f.finding.empty() ? Json(nullptr) : Json(f.finding)},
                   {"count", f.count},
                   {"case_id", f.case_id},
                   {"reproduce", f.reproduce ? Json(*f.reproduce) : Json(nullptr)}});
  }
  return out;
}

Json changes_json(const std::vector<TextChange>& changes) {
  Json out = Json::array();
  for (const auto& c : changes) out.push_back({{"name", c.name}, {"a", c.a}, {"b", c.b}});
  return out;
}

}  // namespace

Json comparison_json(const RunComparison& c) {
  Json figures = Json::array();
  for (const auto& f : c.figures) {
    figures.push_back({{"method", f.method},
                       {"figure", rule_of(f.figure).name},
                       {"a", optional_number(f.a)},
                       {"b", optional_number(f.b)},
                       {"change", optional_number(f.change())},
                       {"step", f.step},
                       {"regression", f.regression}});
  }
  return {{"verdict", c.verdict()},
          {"worse", c.worse()},
          {"grid_hash", c.b.grid_hash},
          {"a", run_json(c.a)},
          {"b", run_json(c.b)},
          {"appeared", flags_json(c.appeared)},
          {"disappeared", flags_json(c.disappeared)},
          {"new_flags", c.new_flags},
          {"regressions", c.regressions},
          {"figures", figures},
          {"versions", changes_json(c.versions)},
          {"environment", changes_json(c.environment)}};
}

}  // namespace arcverify::history

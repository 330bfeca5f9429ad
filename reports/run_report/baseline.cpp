#include "baseline.hpp"

#include <cmath>
#include <set>

#include "arcverify/history/history_store.hpp"
#include "arcverify/solver/problem.hpp"
#include "regression_thresholds.hpp"

namespace arcverify::reports {
namespace {

std::string flag_key(const Summary::Flag& f) {
  return f.case_id + '|' + f.method + '|' + f.kind + '|' + f.detail;
}

// now / before where both are numbers and before is positive; NaN (null) otherwise.
double ratio(double now, double before) {
  return std::isfinite(now) && std::isfinite(before) && before > 0 ? now / before : Summary::nan;
}

Summary::MethodChange method_change(const Summary::MethodFigures& now,
                                    const Summary::MethodFigures& before) {
  Summary::MethodChange c;
  c.median_time_ratio = ratio(now.median_time_s, before.median_time_s);
  c.worst_error_ratio = ratio(now.worst_error, before.worst_error);
  c.worst_error_before = before.worst_error;
  c.worst_error_now = now.worst_error;
  c.ok_before = before.ok;
  c.ok_now = now.ok;
  const double tolerance = std::isnan(now.tolerance_s_max) ? 0.0 : now.tolerance_s_max;
  c.speed_regression = c.median_time_ratio > regression::time_ratio;  // false for NaN
  c.accuracy_regression = now.worst_error > regression::error_ratio * before.worst_error &&
                          now.worst_error > tolerance / regression::error_floor_tolerance_divisor;
  return c;
}

const Summary::MethodFigures* figures_of(const Summary& s, const std::string& method) {
  for (const auto& [name, figures] : s.methods) {
    if (name == method) return &figures;
  }
  return nullptr;
}

long long run_id(const std::string& text) {
  std::size_t used = 0;
  long long id = 0;
  try {
    id = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || id <= 0)
    throw InvalidInput("--baseline-run " + text +
                       ": must be a run id (a positive integer) or "
                       "latest");
  return id;
}

}  // namespace

Baseline load_baseline(const ReportOptions& o) {
  if (!o.baseline_dir.empty() && !o.baseline_db.empty())
    throw InvalidInput("--baseline and --baseline-db: give one baseline, not both");
  if (o.baseline_db.empty() != o.baseline_run.empty())
    throw InvalidInput("--baseline-db and --baseline-run go together (the store and its run)");
  Baseline b;
  if (!o.baseline_dir.empty()) {
    b.summary = read_summary(o.baseline_dir + "/summary.json");
    b.source = o.baseline_dir;
  } else if (!o.baseline_db.empty()) {
    history::HistoryStore store(o.baseline_db);
    // A hunt's run is of its own series, never a report's baseline: `latest` passes over it.
    const long long id =
        o.baseline_run == "latest" ? store.latest_sweep_id() : run_id(o.baseline_run);
    if (store.hunt(id))
      throw InvalidInput("--baseline-run " + o.baseline_run + ": run " + std::to_string(id) +
                         " of " + o.baseline_db +
                         " is a hunt, not a run a report can diff against");
    b.source = o.baseline_db + " run " + std::to_string(id);
    b.summary = summary_from_json(store.summary(id), "baseline " + b.source);
  } else {
    return b;
  }
  b.present = true;
  return b;
}

BaselineDiff diff_baseline(const Baseline& baseline, const Summary& summary) {
  if (!baseline.present) return std::nullopt;
  const Summary& base = baseline.summary;
  Summary::BaselineChange d;
  d.source = baseline.source;
  std::set<std::string> before, now;
  for (const auto& f : base.flags) before.insert(flag_key(f));
  for (const auto& f : summary.flags) {
    now.insert(flag_key(f));
    if (!before.count(flag_key(f))) d.appeared_flags.push_back(f);
  }
  for (const auto& f : base.flags) {
    if (!now.count(flag_key(f))) d.vanished_flags.push_back(f);
  }
  for (const auto& [method, figures] : summary.methods) {
    if (const auto* old = figures_of(base, method)) {
      d.methods.emplace_back(method, method_change(figures, *old));
    }
  }
  return d;
}

}  // namespace arcverify::reports

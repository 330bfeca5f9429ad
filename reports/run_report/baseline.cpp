#include "baseline.hpp"

#include <set>

#include "arcverify/history/history_store.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/solver/problem.hpp"
#include "regression_thresholds.hpp"

namespace arcverify::reports {
namespace {

std::string flag_key(const Json& f) {
  return f.at("case_id").get<std::string>() + '|' + f.at("method").get<std::string>() + '|' +
         f.at("kind").get<std::string>() + '|' + f.at("detail").get<std::string>();
}

Json ratio(const Json& x, const Json& y) {
  return x.is_number() && y.is_number() && y.get<double>() > 0
             ? Json(x.get<double>() / y.get<double>())
             : Json();
}

Json method_change(const Json& now, const Json& before) {
  const Json time_ratio = ratio(now.at("median_time_s"), before.at("median_time_s"));
  const double tolerance = now.value("tolerance_s_max", 0.0);
  const bool slower = time_ratio.is_number() && time_ratio.get<double>() > regression::time_ratio;
  const bool less_accurate =
      now.at("worst_error").is_number() && before.at("worst_error").is_number() &&
      now["worst_error"].get<double>() >
          regression::error_ratio * before["worst_error"].get<double>() &&
      now["worst_error"].get<double>() > tolerance / regression::error_floor_tolerance_divisor;
  return {{"median_time_ratio", time_ratio},
          {"worst_error_ratio", ratio(now.at("worst_error"), before.at("worst_error"))},
          {"worst_error_before", before.at("worst_error")},
          {"worst_error_now", now.at("worst_error")},
          {"ok_before", before.at("ok")},
          {"ok_now", now.at("ok")},
          {"speed_regression", slower},
          {"accuracy_regression", less_accurate}};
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
    b.summary = read_json_file(o.baseline_dir + "/summary.json");
    b.source = o.baseline_dir;
  } else if (!o.baseline_db.empty()) {
    history::HistoryStore store(o.baseline_db);
    const long long id = o.baseline_run == "latest" ? store.latest_id() : run_id(o.baseline_run);
    b.summary = store.summary(id);
    b.source = o.baseline_db + " run " + std::to_string(id);
  } else {
    return b;
  }
  if (!b.summary.is_object() || !b.summary.contains("flags") || !b.summary.contains("methods"))
    throw InvalidInput("baseline " + b.source + ": not an arcverify summary (no flags, methods)");
  b.present = true;
  return b;
}

BaselineDiff diff_baseline(const Baseline& baseline, const Json& summary) {
  BaselineDiff d;
  if (!baseline.present) return d;
  const Json& base = baseline.summary;
  d.present = true;
  std::set<std::string> before, now;
  for (const auto& f : base.at("flags")) before.insert(flag_key(f));
  for (const auto& f : summary.at("flags")) {
    now.insert(flag_key(f));
    if (!before.count(flag_key(f))) d.appeared.push_back(f);
  }
  for (const auto& f : base.at("flags")) {
    if (!now.count(flag_key(f))) d.vanished.push_back(f);
  }
  for (const auto& [method, s] : summary.at("methods").items()) {
    if (base.at("methods").contains(method))
      d.methods[method] = method_change(s, base["methods"][method]);
  }
  return d;
}

}  // namespace arcverify::reports

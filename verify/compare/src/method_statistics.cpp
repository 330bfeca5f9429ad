#include "method_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace arcverify::detail {
namespace {

double median_of_sorted(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Minimum, 10 %, median, 90 % and maximum of the positive times (the plot's candlestick).
std::vector<double> time_quantiles(const std::vector<double>& sorted) {
  const auto positive = std::upper_bound(sorted.begin(), sorted.end(), 0.0);
  const auto count = static_cast<std::size_t>(sorted.end() - positive);
  if (count == 0) return {};
  std::vector<double> q;
  for (double f : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    q.push_back(positive[static_cast<std::ptrdiff_t>(f * static_cast<double>(count - 1))]);
  }
  return q;
}

}  // namespace

void MethodStatistics::add(const MethodResult& r, const RowErrors& e) {
  auto& m = by_method_[r.method];
  auto& s = m.summary;
  ++s.results;
  m.times.push_back(r.wall_time_s);
  s.total_time_s += r.wall_time_s;
  s.claims += r.claimed_s_max.has_value();
  if (r.status != Status::ok) return;
  ++s.ok;
  if (r.proved && *r.proved) ++s.proved;
  if (std::isfinite(e.s_max_rel)) {
    m.errors.push_back(e.s_max_rel);
    s.worst_error = std::max(s.worst_error, e.s_max_rel);
  }
  if (std::isfinite(e.violation)) s.worst_violation = std::max(s.worst_violation, e.violation);
}

void MethodStatistics::summarize(std::map<std::string, MethodSummary>& methods,
                                 const ToleranceOverrides& overrides) {
  for (auto& [method, m] : by_method_) {
    auto& s = methods[method] = m.summary;
    std::sort(m.errors.begin(), m.errors.end());
    std::sort(m.times.begin(), m.times.end());
    s.median_error = median_of_sorted(m.errors);
    s.median_time_s = median_of_sorted(m.times);
    s.time_quantiles = time_quantiles(m.times);
    const MethodTolerance t = effective_tolerance(method, overrides);
    s.tolerance_s_max = t.s_max_rel;
    s.tolerance_feasibility = t.feasibility;
    m = {};
  }
}

}  // namespace arcverify::detail

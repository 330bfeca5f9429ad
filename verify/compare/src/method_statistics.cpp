#include "method_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace arcverify::detail {
namespace {

constexpr double time_fractions[] = {0.0, 0.1, 0.5, 0.9, 1.0};

// The ranks of the median: one, or the two it is the mean of.
void want_median(OrderStatistics& s) {
  if (s.size() == 0) return;
  s.want(s.size() / 2);
  if (s.size() % 2 == 0) s.want(s.size() / 2 - 1);
}

double median(const OrderStatistics& s) {
  if (s.size() == 0) return NAN;
  const std::uint64_t m = s.size() / 2;
  return s.size() % 2 ? s.value(m) : 0.5 * (s.value(m - 1) + s.value(m));
}

// Of the positive times (the plot's candlestick): the rank of fraction f.
std::uint64_t time_rank(const OrderStatistics& s, double f) {
  const std::uint64_t positive = s.size() - s.nonpositive();
  return s.nonpositive() + static_cast<std::uint64_t>(f * static_cast<double>(positive - 1));
}

bool judged_error(const MethodResult& r, const RowErrors& e) {
  return r.status == Status::ok && std::isfinite(e.s_max_rel);
}

}  // namespace

void MethodStatistics::add(const MethodResult& r, const RowErrors& e) {
  auto& m = by_method_[r.method];
  auto& s = m.summary;
  ++s.results;
  m.times.count(r.wall_time_s);
  s.total_time_s += r.wall_time_s;
  s.claims += r.claimed_s_max.has_value();
  if (r.status != Status::ok) return;
  ++s.ok;
  if (r.proved && *r.proved) ++s.proved;
  if (judged_error(r, e)) {
    m.errors.count(e.s_max_rel);
    s.worst_error = std::max(s.worst_error, e.s_max_rel);
  }
  if (std::isfinite(e.violation)) s.worst_violation = std::max(s.worst_violation, e.violation);
}

void MethodStatistics::want_ranks() {
  for (auto& [method, m] : by_method_) {
    want_median(m.errors);
    want_median(m.times);
    if (m.times.size() == m.times.nonpositive()) continue;
    for (double f : time_fractions) m.times.want(time_rank(m.times, f));
  }
  ranks_wanted_ = true;
}

bool MethodStatistics::done() {
  if (!ranks_wanted_) want_ranks();
  return std::all_of(by_method_.begin(), by_method_.end(),
                     [](const auto& m) { return m.second.errors.done() && m.second.times.done(); });
}

void MethodStatistics::see(const MethodResult& r, const RowErrors& e) {
  auto& m = by_method_.at(r.method);
  m.times.see(r.wall_time_s);
  if (judged_error(r, e)) m.errors.see(e.s_max_rel);
}

void MethodStatistics::end_pass() {
  for (auto& [method, m] : by_method_) {
    if (!m.errors.done()) m.errors.end_pass();
    if (!m.times.done()) m.times.end_pass();
  }
}

void MethodStatistics::summarize(std::map<std::string, MethodSummary>& methods,
                                 const ToleranceOverrides& overrides) {
  for (auto& [method, m] : by_method_) {
    auto& s = methods[method] = m.summary;
    // A figure over no data is none, not 0 (summary.json writes null, the documents "-").
    if (m.errors.size() == 0) s.worst_error = NAN;
    s.median_error = median(m.errors);
    s.median_time_s = median(m.times);
    if (m.times.size() > m.times.nonpositive()) {
      for (double f : time_fractions)
        s.time_quantiles.push_back(m.times.value(time_rank(m.times, f)));
    }
    const MethodTolerance t = effective_tolerance(method, overrides);
    s.tolerance_s_max = t.s_max_rel;
    s.tolerance_feasibility = t.feasibility;
    m = {};
  }
}

}  // namespace arcverify::detail

#include "consistency.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify::detail {
namespace {

double median_of_sorted(const std::vector<double>& v) {
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double kappa_key(const Problem& p) {
  return std::strtod(fmt::format("{:.10e}", kappa(p)).c_str(), nullptr);
}

}  // namespace

ConsistencyGroups::ConsistencyGroups(const std::vector<Problem>& cases)
    : group_of_(cases.size(), alone) {
  struct Key {
    int n;
    double kappa_key;  // kappa to 11 significant digits: equal up to the rounding of phi tf^2 / c
    std::uint32_t case_index;
  };
  std::vector<Key> keys;
  keys.reserve(cases.size());
  for (std::size_t c = 0; c < cases.size(); ++c) {
    keys.push_back({cases[c].n, kappa_key(cases[c]), static_cast<std::uint32_t>(c)});
  }
  auto less = [](const Key& a, const Key& b) {
    return std::tie(a.n, a.kappa_key) < std::tie(b.n, b.kappa_key);
  };
  std::sort(keys.begin(), keys.end(), less);
  std::uint32_t groups = 0;
  for (std::size_t first = 0, last = 0; first < keys.size(); first = last) {
    last = first + 1;
    while (last < keys.size() && !less(keys[first], keys[last])) ++last;
    if (last - first < 2) continue;
    for (std::size_t k = first; k < last; ++k) group_of_[keys[k].case_index] = groups;
    ++groups;
  }
}

void ConsistencyGroups::add(const ResultRow& row, std::size_t index, std::uint32_t method,
                            std::uint32_t case_index) {
  const auto& r = row.result;
  const std::uint32_t group = group_of_[case_index];
  if (group == alone || r.status != Status::ok || has_role(r.method, MethodRole::printed) ||
      has_role(r.method, MethodRole::bound)) {
    return;
  }
  entries_.push_back({r.lambda2 * std::pow(row.problem.tf, row.problem.n - 1),
                      static_cast<std::uint32_t>(index), case_index, group, method});
}

std::vector<Flag> ConsistencyGroups::flags(const ToleranceOverrides& overrides,
                                           const std::vector<std::string>& method_names,
                                           const std::vector<const std::string*>& case_ids,
                                           const std::vector<Problem>& cases) {
  auto group_key = [](const Entry& e) { return std::make_pair(e.method, e.group); };
  std::stable_sort(entries_.begin(), entries_.end(),
                   [&](const Entry& a, const Entry& b) { return group_key(a) < group_key(b); });
  std::vector<Flag> out;
  std::vector<double> sorted;
  for (std::size_t first = 0, last = 0; first < entries_.size(); first = last) {
    last = first + 1;
    while (last < entries_.size() && group_key(entries_[last]) == group_key(entries_[first])) {
      ++last;
    }
    if (last - first < 2) continue;
    sorted.clear();
    for (std::size_t j = first; j < last; ++j) sorted.push_back(entries_[j].theta);
    std::sort(sorted.begin(), sorted.end());
    const double mid = median_of_sorted(sorted);
    std::size_t worst = first;
    for (std::size_t j = first + 1; j < last; ++j) {
      if (std::abs(entries_[j].theta - mid) > std::abs(entries_[worst].theta - mid)) worst = j;
    }
    const double spread = std::abs(entries_[worst].theta - mid) / std::abs(mid);
    const std::string& method = method_names[entries_[worst].method];
    const auto role = role_of(method);
    const bool exact = role == MethodRole::subject || role == MethodRole::reference;
    const double tolerance = exact ? check_tol::consistency_exact
                                   : check_tol::consistency_optimizer_factor *
                                         effective_tolerance(method, overrides).s_max_rel;
    if (spread <= tolerance) continue;
    const Entry& e = entries_[worst];
    const Problem& p = cases[e.case_index];
    out.push_back({*case_ids[e.case_index], p, method, CheckKind::consistency,
                   fmt::format("{} cases with n = {}, kappa = {}", last - first, p.n, kappa(p)),
                   spread, tolerance, "", "", "", e.row});
  }
  entries_.clear();
  entries_.shrink_to_fit();
  group_of_.clear();
  group_of_.shrink_to_fit();
  return out;
}

}  // namespace arcverify::detail

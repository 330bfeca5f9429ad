#include "consistency.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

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

void ConsistencyGroups::add(const ResultRow& row, std::size_t index, std::uint32_t method,
                            std::uint32_t case_index) {
  const auto& r = row.result;
  if (r.status != Status::ok || has_role(r.method, MethodRole::printed) ||
      has_role(r.method, MethodRole::bound)) {
    return;
  }
  entries_.push_back(
      {kappa_key(row.problem), r.lambda2 * std::pow(row.problem.tf, row.problem.n - 1),
       static_cast<std::uint32_t>(index), case_index, static_cast<std::uint16_t>(method),
       static_cast<std::int16_t>(row.problem.n)});
}

std::vector<Flag> ConsistencyGroups::flags(const ToleranceOverrides& overrides,
                                           const std::vector<std::string>& method_names,
                                           const std::vector<const std::string*>& case_ids,
                                           const std::vector<Problem>& problems) {
  auto group_key = [](const Entry& e) { return std::make_tuple(e.method, e.n, e.kappa_key); };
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
    const Problem& p = problems[e.case_index];
    out.push_back({*case_ids[e.case_index], p, method, "consistency",
                   fmt::format("{} cases with n = {}, kappa = {}", last - first, p.n, kappa(p)),
                   spread, tolerance, "", "", "", e.row});
  }
  entries_.clear();
  entries_.shrink_to_fit();
  return out;
}

}  // namespace arcverify::detail

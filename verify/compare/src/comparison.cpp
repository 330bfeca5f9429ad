#include "arcverify/compare/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "bound_checks.hpp"

namespace arcverify {
namespace {

double rel(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Equal (n, kappa) up to the rounding of kappa = phi tf^2 / c.
std::string normalized_key(const Problem& p) {
  return fmt::format("{}:{:.10e}", p.n, kappa(p));
}

void add_flag(Comparison& out, std::size_t row, const std::string& kind, const std::string& detail,
              double size, double tolerance) {
  const auto& r = out.rows[row];
  out.flags.push_back(
      {r.case_id, r.problem, r.result.method, kind, detail, size, tolerance, "", "", ""});
  ++out.errors[row].flags;
}

// The methods in the catalogue's order, whatever order the results arrived in; case id -> the
// row of its reference.
std::unordered_map<std::string, std::size_t> index_rows(Comparison& out) {
  std::unordered_map<std::string, std::size_t> reference;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i];
    if (std::find(out.method_order.begin(), out.method_order.end(), r.result.method) ==
        out.method_order.end()) {
      out.method_order.push_back(r.result.method);
    }
    if (has_role(r.result.method, MethodRole::reference)) reference[r.case_id] = i;
  }
  const auto known_order = method_names();
  auto rank = [&](const std::string& m) {
    const auto it = std::find(known_order.begin(), known_order.end(), m);
    return static_cast<std::size_t>(it - known_order.begin());
  };
  std::stable_sort(out.method_order.begin(), out.method_order.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return reference;
}

// The printed formula is expected to differ: what it shows is which erratum bites.
void check_errata_row(Comparison& out, std::size_t i) {
  const auto& row = out.rows[i];
  for (const auto& erratum : check_errata(row.problem)) {
    if (!erratum.bites) continue;
    const double size = erratum.id == "strict-inequality" ? erratum.printed - erratum.corrected
                                                          : rel(erratum.printed, erratum.corrected);
    add_flag(out, i, "erratum", erratum.id, size, tol::closed_form_vs_certified);
  }
}

void check_against_reference(Comparison& out, std::size_t i, const MethodResult& ref,
                             const MethodTolerance& t) {
  const auto& r = out.rows[i].result;
  const auto& e = out.errors[i];
  if (!(e.s_max_rel <= t.s_max_rel)) add_flag(out, i, "s_max_error", "", e.s_max_rel, t.s_max_rel);
  if (!(e.lambda1_rel <= t.s_max_rel)) {
    add_flag(out, i, "lambda1_error", "", e.lambda1_rel, t.s_max_rel);
  }
  if (!(e.lambda2_rel <= t.s_max_rel)) {
    add_flag(out, i, "lambda2_error", "", e.lambda2_rel, t.s_max_rel);
  }
  if (!(e.violation <= t.feasibility))
    add_flag(out, i, "infeasible", "", e.violation, t.feasibility);
  if (!(e.end_velocity_rel <= check_tol::end_velocity_rel)) {
    add_flag(out, i, "end_velocity", "", e.end_velocity_rel, check_tol::end_velocity_rel);
  }
  // A candidate does not say which bound binds (unknown): nothing to compare.
  if (has_role(r.method, MethodRole::subject) && r.active_bound != ActiveBound::unknown &&
      r.active_bound != ActiveBound::both && ref.active_bound != ActiveBound::both &&
      r.active_bound != ref.active_bound) {
    add_flag(out, i, "active_bound",
             fmt::format("{} {} vs {} {}", r.method, to_string(r.active_bound), ref.method,
                         to_string(ref.active_bound)),
             NAN, NAN);
  }
}

// An external candidate's claimed s_max against the one its own coefficients give.
void check_claim(Comparison& out, std::size_t i) {
  const auto& r = out.rows[i].result;
  if (!r.claimed_s_max) return;
  const double d = rel(*r.claimed_s_max, r.s_max);
  if (!(d <= check_tol::claim_rel)) {
    add_flag(out, i, "claim",
             fmt::format("claimed s_max {:.17g}, its coefficients give {:.17g}", *r.claimed_s_max,
                         r.s_max),
             d, check_tol::claim_rel);
  }
}

void check_row(Comparison& out, std::size_t i, const MethodResult* ref,
               const ToleranceOverrides& overrides) {
  const auto& row = out.rows[i];
  const auto& r = row.result;
  auto& e = out.errors[i];
  e.s_max_rel = e.lambda1_rel = e.lambda2_rel = e.end_velocity_rel = NAN;
  e.violation = r.max_accel_ratio - 1.0;
  const auto role = role_of(r.method);
  if (role == MethodRole::reference && !ref) {
    add_flag(out, i, "reference", std::string(to_string(r.status)) + ": " + r.message, NAN, NAN);
    return;
  }
  // The reference's interval rests on the rounding model only where its proof failed.
  // The detail is the proof's reason: the message after the catalogue's "interval not proved: ".
  if (role == MethodRole::reference && r.proved && !*r.proved) {
    constexpr std::string_view marker = "interval not proved: ";
    const auto why = r.message.find(marker);
    add_flag(out, i, "unproved",
             why == std::string::npos ? r.message : r.message.substr(why + marker.size()), NAN,
             NAN);
  }
  if (ref) {
    e.s_max_rel = rel(r.s_max, ref->s_max);
    e.lambda1_rel = rel(r.lambda1, ref->lambda1);
    e.lambda2_rel = rel(r.lambda2, ref->lambda2);
    e.end_velocity_rel = std::abs(r.end_velocity) * row.problem.tf / std::abs(ref->s_max);
  }
  if (role == MethodRole::printed) {
    check_errata_row(out, i);
    return;
  }
  if (r.status != Status::ok) {
    add_flag(out, i, "status", std::string(to_string(r.status)) + ": " + r.message, NAN, NAN);
    return;
  }
  // Another problem than the reference's: the bound checks judge it (bound_checks.hpp); its own
  // point must still be feasible.
  if (role == MethodRole::bound) {
    e.s_max_rel = e.lambda1_rel = e.lambda2_rel = e.end_velocity_rel = NAN;
    const double feasibility = effective_tolerance(r.method, overrides).feasibility;
    if (!(e.violation <= feasibility)) add_flag(out, i, "infeasible", "", e.violation, feasibility);
    return;
  }
  check_claim(out, i);
  // Without a reference for this case, the reference's own flag says so.
  if (ref) check_against_reference(out, i, *ref, effective_tolerance(r.method, overrides));
}

// Equal (n, kappa): the normalized answer theta2 = lambda2 tf^(n-1) must agree.
void check_consistency(Comparison& out, const ToleranceOverrides& overrides) {
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i];
    if (r.result.status != Status::ok || has_role(r.result.method, MethodRole::printed) ||
        has_role(r.result.method, MethodRole::bound)) {
      continue;
    }
    groups[{r.result.method, normalized_key(r.problem)}].push_back(i);
  }
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    std::vector<double> theta;
    for (std::size_t i : members) {
      const auto& r = out.rows[i];
      theta.push_back(r.result.lambda2 * std::pow(r.problem.tf, r.problem.n - 1));
    }
    const double mid = median(theta);
    std::size_t worst = 0;
    for (std::size_t j = 1; j < theta.size(); ++j) {
      if (std::abs(theta[j] - mid) > std::abs(theta[worst] - mid)) worst = j;
    }
    const double spread = rel(theta[worst], mid);
    const auto role = role_of(key.first);
    const bool exact = role == MethodRole::subject || role == MethodRole::reference;
    const double tolerance = exact ? check_tol::consistency_exact
                                   : check_tol::consistency_optimizer_factor *
                                         effective_tolerance(key.first, overrides).s_max_rel;
    if (!(spread <= tolerance)) {
      const auto& p = out.rows[members[worst]].problem;
      add_flag(out, members[worst], "consistency",
               fmt::format("{} cases with n = {}, kappa = {}", members.size(), p.n, kappa(p)),
               spread, tolerance);
    }
  }
}

void summarize(Comparison& out, const ToleranceOverrides& overrides) {
  std::map<std::string, std::vector<double>> errors, times;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i].result;
    auto& s = out.methods[r.method];
    ++s.results;
    times[r.method].push_back(r.wall_time_s);
    s.total_time_s += r.wall_time_s;
    if (r.status != Status::ok) continue;
    ++s.ok;
    if (r.proved && *r.proved) ++s.proved;
    if (std::isfinite(out.errors[i].s_max_rel)) {
      errors[r.method].push_back(out.errors[i].s_max_rel);
      s.worst_error = std::max(s.worst_error, out.errors[i].s_max_rel);
    }
    if (std::isfinite(out.errors[i].violation)) {
      s.worst_violation = std::max(s.worst_violation, out.errors[i].violation);
    }
  }
  for (auto& [method, s] : out.methods) {
    s.median_error = median(errors[method]);
    s.median_time_s = median(times[method]);
    const MethodTolerance t = effective_tolerance(method, overrides);
    s.tolerance_s_max = t.s_max_rel;
    s.tolerance_feasibility = t.feasibility;
  }
  for (const auto& f : out.flags) {
    auto& s = out.methods[f.method];
    ++(f.known() ? s.known_flags : s.new_flags);
  }
}

// Row-level new-flag counts (for the CSV and JUnit).
void count_row_flags(Comparison& out) {
  std::unordered_map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    row_of[out.rows[i].case_id + '\x1f' + out.rows[i].result.method] = i;
  }
  for (const auto& f : out.flags) {
    if (!f.known()) ++out.errors[row_of[f.case_id + '\x1f' + f.method]].new_flags;
  }
}

}  // namespace

Comparison compare(std::vector<ResultRow> rows, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry) {
  Comparison out;
  out.registry = std::move(registry);
  out.rows = std::move(rows);
  out.errors.resize(out.rows.size());
  const auto reference = index_rows(out);
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto it = reference.find(out.rows[i].case_id);
    const MethodResult* ref =
        it != reference.end() && out.rows[it->second].result.status == Status::ok
            ? &out.rows[it->second].result
            : nullptr;
    check_row(out, i, ref, overrides);
  }
  check_consistency(out, overrides);
  for (const auto& b : detail::check_bounds(out, overrides)) {
    add_flag(out, b.row, b.kind, b.detail, b.size, b.tolerance);
  }
  std::map<std::string, long long> results;
  for (const auto& row : out.rows) ++results[row.result.method];
  out.known_flags = mark_known(out.flags, out.registry, results);
  out.new_flags = static_cast<long long>(out.flags.size()) - out.known_flags;
  summarize(out, overrides);
  count_row_flags(out);
  return out;
}

}  // namespace arcverify

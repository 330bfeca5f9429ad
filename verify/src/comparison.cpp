#include "arcverify/verify/comparison.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <unordered_map>

#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "arcverify/verify/json_io.hpp"
#include "arcverify/verify/registry.hpp"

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

bool matches(const KnownFinding& k, const Flag& f) {
  return (k.method.empty() || k.method == f.method) && (k.kind.empty() || k.kind == f.kind) &&
         (k.detail.empty() || k.detail == f.detail) &&
         (k.detail_contains.empty() || f.detail.find(k.detail_contains) != std::string::npos);
}

// Equal (n, kappa) up to the rounding of kappa = phi tf^2 / c.
std::string normalized_key(const Problem& p) {
  return fmt::format("{}:{:.10e}", p.n, kappa(p));
}

}  // namespace

std::vector<ResultRow> read_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(path + ": cannot be read");
  std::vector<ResultRow> rows;
  std::string line;
  long long number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const Json j = Json::parse(line);
      rows.push_back(
          {j.at("case_id").get<std::string>(), case_from_json(j.at("case")), result_from_json(j)});
    } catch (const std::exception& e) {
      throw InvalidInput(fmt::format("{}:{}: not a result line: {}", path, number, e.what()));
    }
  }
  return rows;
}

std::vector<KnownFinding> load_registry(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InvalidInput(
        fmt::format("{}:{}: syntax error: {}", path, e.source().begin.line, e.description()));
  }
  std::vector<KnownFinding> out;
  for (const auto& [key, node] : root) {
    if (key.str() != "finding") {
      throw InvalidInput(fmt::format("{}:{}: {}: unknown key; allowed: finding", path,
                                     node.source().begin.line, key.str()));
    }
  }
  const auto* list = root["finding"].as_array();
  if (!list) return out;
  for (const auto& item : *list) {
    const auto* t = item.as_table();
    if (!t)
      throw InvalidInput(
          fmt::format("{}:{}: finding must be a table", path, item.source().begin.line));
    KnownFinding k;
    for (const auto& [key, value] : *t) {
      const std::string name(key.str());
      const auto text = value.value<std::string>();
      if (!text) {
        throw InvalidInput(fmt::format("{}:{}: finding.{} must be a string", path,
                                       value.source().begin.line, name));
      }
      if (name == "id")
        k.id = *text;
      else if (name == "reason")
        k.reason = *text;
      else if (name == "method")
        k.method = *text;
      else if (name == "kind")
        k.kind = *text;
      else if (name == "detail")
        k.detail = *text;
      else if (name == "detail_contains")
        k.detail_contains = *text;
      else {
        throw InvalidInput(fmt::format(
            "{}:{}: finding.{}: unknown key; allowed: id, reason, method, kind, detail, "
            "detail_contains",
            path, value.source().begin.line, name));
      }
    }
    if (k.id.empty() || k.reason.empty() || k.kind.empty()) {
      throw InvalidInput(fmt::format("{}:{}: a finding needs id, reason and kind", path,
                                     item.source().begin.line));
    }
    out.push_back(k);
  }
  return out;
}

Tolerances tolerances_for(const std::string& method,
                          const std::map<std::string, ToleranceOverride>& overrides) {
  Tolerances t;
  if (const auto* d = tol::method_tolerance(method)) t = {d->s_max_rel, d->feasibility};
  if (const auto it = overrides.find(method); it != overrides.end()) {
    if (it->second.s_max_rel > 0) t.s_max_rel = it->second.s_max_rel;
    if (it->second.feasibility > 0) t.feasibility = it->second.feasibility;
  }
  return t;
}

Comparison compare(std::vector<ResultRow> rows,
                   const std::map<std::string, ToleranceOverride>& overrides,
                   std::vector<KnownFinding> registry) {
  Comparison out;
  out.registry = std::move(registry);
  out.rows = std::move(rows);
  out.errors.resize(out.rows.size());

  std::unordered_map<std::string, std::size_t> reference;  // case_id -> row of certified
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i];
    if (std::find(out.method_order.begin(), out.method_order.end(), r.result.method) ==
        out.method_order.end()) {
      out.method_order.push_back(r.result.method);
    }
    if (r.result.method == "certified") reference[r.case_id] = i;
  }

  // Report order: the registry's, whatever order the results arrived in.
  const auto known_order = method_names();
  auto rank = [&](const std::string& m) {
    const auto it = std::find(known_order.begin(), known_order.end(), m);
    return it == known_order.end() ? known_order.size()
                                   : static_cast<std::size_t>(it - known_order.begin());
  };
  std::stable_sort(out.method_order.begin(), out.method_order.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });

  auto flag = [&](std::size_t row, const std::string& kind, const std::string& detail, double size,
                  double tolerance) {
    const auto& r = out.rows[row];
    out.flags.push_back(
        {r.case_id, r.problem, r.result.method, kind, detail, size, tolerance, "", ""});
    ++out.errors[row].flags;
  };

  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& row = out.rows[i];
    const auto& r = row.result;
    auto& e = out.errors[i];
    e.s_max_rel = e.lambda1_rel = e.lambda2_rel = e.end_velocity_rel = NAN;
    e.violation = r.max_accel_ratio - 1.0;
    const auto ref_it = reference.find(row.case_id);
    const MethodResult* ref = nullptr;
    if (ref_it != reference.end() && out.rows[ref_it->second].result.status == Status::ok) {
      ref = &out.rows[ref_it->second].result;
    }
    if (r.method == "certified" && !ref) {
      flag(i, "reference", std::string(to_string(r.status)) + ": " + r.message, NAN, NAN);
      continue;
    }
    if (ref) {
      e.s_max_rel = rel(r.s_max, ref->s_max);
      e.lambda1_rel = rel(r.lambda1, ref->lambda1);
      e.lambda2_rel = rel(r.lambda2, ref->lambda2);
      e.end_velocity_rel = std::abs(r.end_velocity) * row.problem.tf / std::abs(ref->s_max);
    }
    if (r.method == "paper_printed") {
      // The printed formula is expected to differ: what it shows is which erratum bites.
      for (const auto& erratum : check_errata(row.problem)) {
        if (!erratum.bites) continue;
        const double size = erratum.id == "strict-inequality"
                                ? erratum.printed - erratum.corrected
                                : rel(erratum.printed, erratum.corrected);
        flag(i, "erratum", erratum.id, size, tol::closed_form_vs_certified);
      }
      continue;
    }
    const Tolerances t = tolerances_for(r.method, overrides);
    if (r.status != Status::ok) {
      flag(i, "status", std::string(to_string(r.status)) + ": " + r.message, NAN, NAN);
      continue;
    }
    if (!ref) continue;  // no reference for this case: the reference's own flag says so
    if (!(e.s_max_rel <= t.s_max_rel)) flag(i, "s_max_error", "", e.s_max_rel, t.s_max_rel);
    if (!(e.lambda1_rel <= t.s_max_rel)) flag(i, "lambda1_error", "", e.lambda1_rel, t.s_max_rel);
    if (!(e.lambda2_rel <= t.s_max_rel)) flag(i, "lambda2_error", "", e.lambda2_rel, t.s_max_rel);
    if (!(e.violation <= t.feasibility)) flag(i, "infeasible", "", e.violation, t.feasibility);
    if (!(e.end_velocity_rel <= check_tol::end_velocity_rel)) {
      flag(i, "end_velocity", "", e.end_velocity_rel, check_tol::end_velocity_rel);
    }
    if (r.method == "closed_form" && r.active_bound != ActiveBound::both &&
        ref->active_bound != ActiveBound::both && r.active_bound != ref->active_bound) {
      flag(i, "active_bound",
           fmt::format("closed_form {} vs certified {}", to_string(r.active_bound),
                       to_string(ref->active_bound)),
           NAN, NAN);
    }
  }

  // Equal (n, kappa): the normalized answer theta2 = lambda2 tf^(n-1) must agree.
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i];
    if (r.result.status != Status::ok || r.result.method == "paper_printed") continue;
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
    const bool exact = key.first == "closed_form" || key.first == "certified";
    const double tolerance =
        exact ? check_tol::consistency_exact : 2.0 * tolerances_for(key.first, overrides).s_max_rel;
    if (!(spread <= tolerance)) {
      flag(members[worst], "consistency",
           fmt::format("{} cases with n = {}, kappa = {}", members.size(),
                       out.rows[members[worst]].problem.n, kappa(out.rows[members[worst]].problem)),
           spread, tolerance);
    }
  }

  for (auto& f : out.flags) {
    for (auto& k : out.registry) {
      if (matches(k, f)) {
        f.known_id = k.id;
        f.known_reason = k.reason;
        ++k.matched;
        break;
      }
    }
    if (f.known())
      ++out.known_flags;
    else
      ++out.new_flags;
  }

  std::map<std::string, std::vector<double>> errors, times;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    const auto& r = out.rows[i].result;
    auto& s = out.methods[r.method];
    ++s.results;
    times[r.method].push_back(r.wall_time_s);
    s.total_time_s += r.wall_time_s;
    if (r.status == Status::ok) {
      ++s.ok;
      if (std::isfinite(out.errors[i].s_max_rel)) {
        errors[r.method].push_back(out.errors[i].s_max_rel);
        s.worst_error = std::max(s.worst_error, out.errors[i].s_max_rel);
      }
      if (std::isfinite(out.errors[i].violation)) {
        s.worst_violation = std::max(s.worst_violation, out.errors[i].violation);
      }
    }
  }
  for (auto& [method, s] : out.methods) {
    s.median_error = median(errors[method]);
    s.median_time_s = median(times[method]);
    const Tolerances t = tolerances_for(method, overrides);
    s.tolerance_s_max = t.s_max_rel;
    s.tolerance_feasibility = t.feasibility;
  }
  for (std::size_t i = 0; i < out.flags.size(); ++i) {
    auto& s = out.methods[out.flags[i].method];
    if (out.flags[i].known())
      ++s.known_flags;
    else
      ++s.new_flags;
  }
  // Row-level new-flag counts (for the CSV and JUnit).
  std::unordered_map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    row_of[out.rows[i].case_id + '\x1f' + out.rows[i].result.method] = i;
  }
  for (const auto& f : out.flags) {
    if (!f.known()) ++out.errors[row_of[f.case_id + '\x1f' + f.method]].new_flags;
  }
  return out;
}

}  // namespace arcverify

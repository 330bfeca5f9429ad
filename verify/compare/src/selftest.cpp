#include "arcverify/compare/selftest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/closed_form.hpp"

namespace arcverify {
namespace {

// Both regimes and the switch, small n and larger: n in {3, 4, 5, 8}, kappa in {0.5, 50, 5000}
// and at the switch, t_f in {1, 3}, c = 1.
std::vector<Problem> selftest_cases() {
  std::vector<Problem> cases;
  for (int n : {3, 4, 5, 8}) {
    for (double k : {0.5, 50.0, 5000.0, switch_kappa(n)}) {
      for (double tf : {1.0, 3.0}) cases.push_back({n, tf, k / (tf * tf), 1.0});
    }
  }
  return cases;
}

// Every method compared with the reference that is not an optimizer, and the catalogue's first
// three optimizers (Ipopt and two NLopt methods): enough to show each check, fast enough for a
// selftest. The bound methods' checks have their own boundary tests (test_compare).
const std::vector<std::string>& selftest_methods() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    int optimizers = 0;
    for (const auto& m : all_methods()) {
      if (m.role == MethodRole::bound) continue;
      if (m.role != MethodRole::optimizer || ++optimizers <= 3) out.push_back(m.name);
    }
    return out;
  }();
  return names;
}

// The second optimizer of the list (the first is Ipopt, whose status the selftest falsifies).
const std::string& degraded_optimizer() {
  static const std::string name = [] {
    int optimizers = 0;
    for (const auto& m : selftest_methods()) {
      if (has_role(m, MethodRole::optimizer) && ++optimizers == 2) return m;
    }
    throw std::logic_error("selftest: fewer than two optimizers in the catalogue");
  }();
  return name;
}

std::vector<ResultRow> run_cases(const std::vector<Problem>& cases) {
  std::vector<ResultRow> rows;
  for (const auto& p : cases) {
    for (const auto& m : selftest_methods()) {
      rows.push_back({case_id(p), p, run_method(*find_method(m), p, {})});
    }
  }
  return rows;
}

ResultRow& row_of(std::vector<ResultRow>& rows, const std::string& case_id,
                  const std::string& method) {
  for (auto& r : rows) {
    if (r.case_id == case_id && r.result.method == method) return r;
  }
  throw std::runtime_error("selftest: no row " + case_id + " " + method);
}

void scale_coefficients(ResultRow& row, double factor) {
  row.result.lambda1 *= factor;
  row.result.lambda2 *= factor;
  fill_derived(row.problem, row.result);
}

struct Plan {
  PlantedFault fault;
  std::vector<ResultRow> rows;
};

std::string find_case(const std::vector<Problem>& cases, int n, double k) {
  for (const auto& p : cases) {
    if (p.n == n && std::abs(kappa(p) - k) <= 1e-9 * k) return case_id(p);
  }
  throw std::runtime_error("selftest: no case n = " + std::to_string(n));
}

// Each fault planted in a copy of the clean rows, in a case of each regime and at the switch.
// Faults are planted in results, never through a switch in the methods' own code.
std::vector<Plan> plant_faults(const std::vector<Problem>& cases,
                               const std::vector<ResultRow>& clean) {
  const std::string peak = find_case(cases, 3, 5000.0);         // velocity peak binds
  const std::string end = find_case(cases, 4, 0.5);             // end deceleration binds
  const std::string sw = find_case(cases, 5, switch_kappa(5));  // both, at the switch
  std::vector<Plan> plans;
  {
    // Both closed-form constants x (1 + 1e-6) scale lambda2 = min(A, B) by the same factor.
    std::vector<ResultRow> rows = clean;
    for (auto& row : rows) {
      if (has_role(row.result.method, MethodRole::subject)) scale_coefficients(row, 1.0 + 1e-6);
    }
    plans.push_back({{"closed-form-constants", "closed form's constants x (1 + 1e-6)", peak,
                      "closed_form", false, ""},
                     rows});
  }
  {
    std::vector<ResultRow> rows = clean;
    scale_coefficients(row_of(rows, end, "closed_form"), 1.0 + 1e-4);
    plans.push_back({{"too-long", "closed_form result made 1e-4 too long (so infeasible)", end,
                      "closed_form", false, ""},
                     rows});
  }
  {
    std::vector<ResultRow> rows = clean;
    const std::string& optimizer = degraded_optimizer();
    scale_coefficients(row_of(rows, sw, optimizer), 1.0 - 1e-6);
    plans.push_back(
        {{"optimizer-degraded", optimizer + " result degraded by 1e-6", sw, optimizer, false, ""},
         rows});
  }
  {
    // Ipopt stopped after 2 iterations, its status then claimed ok.
    std::vector<ResultRow> rows = clean;
    auto& row = row_of(rows, peak, "ipopt");
    OptionOverrides o;
    add_override(o, "ipopt.max_iter=2");
    add_override(o, "ipopt.max_rounds=1");
    row.result = run_method(*find_method("ipopt"), row.problem, o);
    row.result.status = Status::ok;
    row.result.message = "Ipopt: Solve_Succeeded (planted lie)";
    plans.push_back({{"status-lie", "ipopt stopped after 2 iterations, status claimed ok", peak,
                      "ipopt", false, ""},
                     rows});
  }
  return plans;
}

}  // namespace

bool SelftestOutcome::passed() const {
  return clean_new_flags == 0 &&
         std::all_of(faults.begin(), faults.end(), [](const auto& f) { return f.caught; });
}

SelftestOutcome run_selftest(const std::vector<KnownFinding>& registry) {
  const auto cases = selftest_cases();
  SelftestOutcome out;
  out.cases = static_cast<long long>(cases.size());
  const auto clean = run_cases(cases);
  const auto c = compare(clean, {}, registry);
  out.clean_new_flags = c.new_flags;
  out.clean_known_flags = c.known_flags;
  for (const auto& f : c.flags) {
    if (!f.known() && out.clean_flag_examples.size() < 10) {
      out.clean_flag_examples.push_back(f.case_id + " " + f.method + " " +
                                        std::string(check_name(f.kind)) + " " + f.detail);
    }
  }
  auto plans = plant_faults(cases, clean);
  for (auto& plan : plans) {
    const auto judged = compare(plan.rows, {}, registry);
    std::set<std::string> kinds;
    for (const auto& f : judged.flags) {
      if (!f.known() && f.case_id == plan.fault.case_id && f.method == plan.fault.method) {
        kinds.insert(std::string(check_name(f.kind)));
      }
    }
    plan.fault.caught = !kinds.empty();
    for (const auto& k : kinds)
      plan.fault.caught_as += (plan.fault.caught_as.empty() ? "" : ", ") + k;
    out.faults.push_back(plan.fault);
  }
  return out;
}

}  // namespace arcverify

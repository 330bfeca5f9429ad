#include "arcverify/verify/selftest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "arcverify/solver/methods.hpp"
#include "arcverify/verify/registry.hpp"

namespace arcverify {
namespace {

// Both regimes and the switch, small n and larger.
Grid selftest_grid() {
  return parse_grid(R"([grid]
n = [3, 4, 5, 8]
kappa = [0.5, 50.0, 5000.0]
switch_offsets = [0.0]
tf = [1.0, 3.0]
c = [1.0]
[run]
methods = ["closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp", "nlopt_cobyla"]
)",
                    "selftest grid");
}

std::vector<ResultRow> run_grid(const Grid& grid, const OptionOverrides& overrides) {
  std::vector<ResultRow> rows;
  for (const auto& c : grid.cases) {
    for (const auto& m : grid.methods) {
      rows.push_back({c.id(), c.problem, run_method(*find_method(m), c.problem, overrides)});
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

}  // namespace

bool SelftestOutcome::passed() const {
  return clean_new_flags == 0 &&
         std::all_of(faults.begin(), faults.end(), [](const auto& f) { return f.caught; });
}

SelftestOutcome run_selftest(const std::vector<KnownFinding>& registry) {
  const Grid grid = selftest_grid();
  SelftestOutcome out;
  out.cases = static_cast<long long>(grid.cases.size());
  const auto clean = run_grid(grid, {});
  {
    const auto c = compare(clean, {}, registry);
    out.clean_new_flags = c.new_flags;
    out.clean_known_flags = c.known_flags;
    for (const auto& f : c.flags) {
      if (!f.known() && out.clean_flag_examples.size() < 10) {
        out.clean_flag_examples.push_back(f.case_id + " " + f.method + " " + f.kind + " " +
                                          f.detail);
      }
    }
  }
  // The cases the faults are planted in: one per regime and the switch.
  auto find_case = [&](int n, double k) {
    for (const auto& c : grid.cases) {
      if (c.problem.n == n && std::abs(kappa(c.problem) - k) <= 1e-9 * k) return c.id();
    }
    throw std::runtime_error("selftest: no case n = " + std::to_string(n));
  };
  const std::string peak = find_case(3, 5000.0);         // velocity peak binds
  const std::string end = find_case(4, 0.5);             // end deceleration binds
  const std::string sw = find_case(5, switch_kappa(5));  // both, at the switch

  struct Plan {
    PlantedFault fault;
    std::vector<ResultRow> rows;
  };
  std::vector<Plan> plans;
  {
    // The closed form's constants perturbed by 1e-6 relative, through its explicit option.
    OptionOverrides o;
    add_override(o, "closed_form.constant_perturbation=1e-6");
    std::vector<ResultRow> rows = clean;
    const auto perturbed = run_grid(grid, o);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].result.method == "closed_form") rows[i] = perturbed[i];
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
    scale_coefficients(row_of(rows, sw, "nlopt_slsqp"), 1.0 - 1e-6);
    plans.push_back({{"optimizer-degraded", "nlopt_slsqp result degraded by 1e-6", sw,
                      "nlopt_slsqp", false, ""},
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
  for (auto& plan : plans) {
    const auto c = compare(plan.rows, {}, registry);
    std::set<std::string> kinds;
    for (const auto& f : c.flags) {
      if (!f.known() && f.case_id == plan.fault.case_id && f.method == plan.fault.method) {
        kinds.insert(f.kind);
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

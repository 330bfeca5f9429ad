// The soak (label soak, outside CI): a large seeded random family through the real sweep (worker
// processes, results on disk) and the comparison, counting what must never happen. Two families:
// closed_form and certified on --cases problems, every optimizer (and certified, their reference)
// on --optimizer-cases. Independently of the comparison, each ok result's |a|/Phi is sampled
// densely: a sampled value past the method's feasibility tolerance that the comparison did not
// flag is an unflagged infeasible result, the one figure that must be 0.
//
//   arcverify_soak --cases 1000000 --optimizer-cases 100000 --seed 1 --jobs 2 --out DIR
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/reports/report.hpp"
#include "arcverify/solver/trajectory.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "random_problem.hpp"

namespace arcverify {
namespace {

constexpr int n_lo = 3, n_hi = 60;
constexpr double kappa_lo = 1e-6, kappa_hi = 1e12;
// Samples of |a|/Phi over [0, 1] per result: a lower bound of the true maximum.
constexpr int feasibility_samples = 1025;

struct Tally {
  long long results = 0, ok = 0, crashed = 0, other_status = 0;
  long long new_flags = 0, known_flags = 0, unflagged_infeasible = 0;
  double worst_error = 0.0;                    // s_max, relative to certified, over ok results
  double worst_sampled_violation = -INFINITY;  // sampled max |a|/Phi - 1, over ok results
  std::map<std::string, long long> new_by_kind;
};

double sampled_violation(const ResultRow& row) {
  const auto& p = row.problem;
  const ScaledCoefficients s = scale(p, {row.result.lambda1, row.result.lambda2});
  double worst = 0.0;
  for (int i = 0; i < feasibility_samples; ++i) {
    const double tau = static_cast<double>(i) / (feasibility_samples - 1);
    const double ratio = accel_ratio(p.n, kappa(p), s, tau);
    if (!(ratio <= worst)) worst = ratio;  // NaN sticks
  }
  return worst - 1.0;
}

Grid random_grid(long long count, unsigned seed, const std::vector<std::string>& methods) {
  std::mt19937_64 rng(seed);
  Grid grid;
  grid.source = fmt::format("soak: {} random cases, seed {}", count, seed);
  grid.text = fmt::format("# {}; n {}..{}, kappa log-uniform {:g}..{:g}\n", grid.source, n_lo, n_hi,
                          kappa_lo, kappa_hi);
  std::set<std::string> ids;
  while (static_cast<long long>(grid.cases.size()) < count) {
    GridCase c{test::random_problem(rng, n_lo, n_hi, kappa_lo, kappa_hi)};
    if (ids.insert(c.id()).second) grid.cases.push_back(c);
  }
  grid.case_timeout_s = 60.0;
  set_methods(grid, methods);
  return grid;
}

std::map<std::string, Tally> tally(const Comparison& cmp) {
  std::map<std::pair<std::string, std::string>, bool> flagged;
  std::map<std::string, Tally> out;
  for (const auto& f : cmp.flags) {
    flagged[{f.case_id, f.method}] = true;
    auto& t = out[f.method];
    if (f.known()) {
      ++t.known_flags;
    } else {
      ++t.new_flags;
      ++t.new_by_kind[std::string(check_name(f.kind))];
    }
  }
  for (const auto& row : cmp.rows) {
    auto& t = out[row.result.method];
    ++t.results;
    if (row.result.status == Status::crashed) ++t.crashed;
    if (row.result.status != Status::ok) {
      t.other_status += row.result.status != Status::crashed;
      continue;
    }
    ++t.ok;
    if (std::isfinite(row.errors.s_max_rel)) {
      t.worst_error = std::max(t.worst_error, row.errors.s_max_rel);
    }
    const double v = sampled_violation(row);
    if (!(v <= t.worst_sampled_violation)) t.worst_sampled_violation = v;
    const double allowed = effective_tolerance(row.result.method, {}).feasibility;
    if (!(v <= allowed) && !flagged.count({row.case_id, row.result.method})) {
      ++t.unflagged_infeasible;
      std::cerr << fmt::format("UNFLAGGED INFEASIBLE {} {}: sampled |a|/Phi - 1 = {:.3e}\n",
                               row.case_id, row.result.method, v);
    }
  }
  return out;
}

void print(const std::string& family, const std::map<std::string, Tally>& tallies, double wall_s) {
  std::cout << fmt::format("\n### {} ({:.0f} s wall)\n\n", family, wall_s);
  std::cout << "| method | results | ok | crashed | other status | new flags | known flags | "
               "unflagged infeasible | worst s_max error | worst sampled violation |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [method, t] : tallies) {
    std::cout << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2e} | {:.2e} |\n",
                             method, t.results, t.ok, t.crashed, t.other_status, t.new_flags,
                             t.known_flags, t.unflagged_infeasible, t.worst_error,
                             t.worst_sampled_violation);
    for (const auto& [kind, count] : t.new_by_kind) {
      std::cout << fmt::format("|  new {}: {} | | | | | | | | | |\n", kind, count);
    }
  }
}

// One family: sweep, compare, tally. Returns the unflagged infeasible results and crashes.
long long run_family(const std::string& family, const Grid& grid, const std::string& dir,
                     int jobs) {
  const auto start = std::chrono::steady_clock::now();
  SweepOptions options;
  options.out_dir = dir;
  options.jobs = jobs;
  options.command = "arcverify_soak (" + grid.source + ")";
  run_sweep(grid, options);
  Comparison cmp = compare(read_results(dir + "/results.jsonl"), {},
                           load_registry(reports::default_registry_path()));
  const auto tallies = tally(cmp);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print(family, tallies, wall);
  long long bad = 0;
  for (const auto& [method, t] : tallies) bad += t.unflagged_infeasible + t.crashed;
  return bad;
}

std::vector<std::string> optimizers_and_reference() {
  std::vector<std::string> out;
  for (const auto& m : all_methods()) {
    if (m.role == MethodRole::optimizer || m.role == MethodRole::reference) out.push_back(m.name);
  }
  return out;
}

}  // namespace
}  // namespace arcverify

int main(int argc, char** argv) {
  using namespace arcverify;
  CLI::App app{"arcverify soak: a large random family through the sweep and the comparison"};
  long long cases = 1000000, optimizer_cases = 100000;
  unsigned seed = 1;
  int jobs = 2;
  std::string out;
  app.add_option("--cases", cases, "cases for closed_form and certified")
      ->check(CLI::Range(0LL, 100000000LL));
  app.add_option("--optimizer-cases", optimizer_cases, "cases for every optimizer")
      ->check(CLI::Range(0LL, 100000000LL));
  app.add_option("--seed", seed, "random seed");
  app.add_option("--jobs,-j", jobs, "worker processes")->check(CLI::Range(1, 1024));
  app.add_option("--out", out, "directory for the two sweeps (must not exist)")->required();
  CLI11_PARSE(app, argc, argv);
  if (std::filesystem::exists(out)) {
    std::cerr << "arcverify_soak: --out " << out << " exists; give a new directory\n";
    return 2;
  }
  std::filesystem::create_directories(out);
  std::cout << fmt::format("## Soak: seed {}, n {}..{}, kappa log-uniform {:g}..{:g}, jobs {}\n",
                           seed, n_lo, n_hi, kappa_lo, kappa_hi, jobs);
  long long bad = 0;
  if (cases > 0) {
    bad +=
        run_family(fmt::format("closed_form and certified, {} cases", cases),
                   random_grid(cases, seed, {"closed_form", "certified"}), out + "/closed", jobs);
  }
  if (optimizer_cases > 0) {
    bad += run_family(fmt::format("every optimizer, {} cases", optimizer_cases),
                      random_grid(optimizer_cases, seed + 1, optimizers_and_reference()),
                      out + "/optimizers", jobs);
  }
  std::cout << fmt::format("\ncrashes + unflagged infeasible results: {}\n", bad);
  return bad == 0 ? 0 : 1;
}

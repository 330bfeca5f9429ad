#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/problem.hpp"
#include "commands.hpp"
#include "solve_case.hpp"

namespace arcverify::cli {
namespace {

struct SolveArgs {
  SolveRequest request;
  std::string format = "table";
  SolveCheck check;
};

std::string show(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : "-";
}

// The best-possible methods solve wider problems than the paper's (docs/design.md §2.9, §2.10):
// which one each s_max answers, with the bracket where there is one.
void print_what_each_answers(const Problem& problem, const std::vector<MethodResult>& results) {
  bool any = false;
  for (const auto& r : results) any = any || has_role(r.method, MethodRole::bound);
  if (!any) return;
  fmt::print("what each s_max is the best of:\n");
  for (const auto& r : results) {
    const auto role = role_of(r.method);
    const auto kind = bound_kind_of(r.method);
    std::string what;
    if (kind == BoundKind::limit) {
      what = "any trajectory at all (the physical limit, closed form)";
    } else if (kind == BoundKind::transcription) {
      what = "any trajectory at all, discretized: a certified lower bound of the limit";
    } else if (kind == BoundKind::polynomial) {
      what = fmt::format("any polynomial of degree {} at rest at both ends",
                         polynomial_degree(r, problem));
      if (r.s_bracket) {
        what += fmt::format(": in [{:.12g}, {:.12g}] m", r.s_bracket->first, r.s_bracket->second);
      }
    } else if (role == MethodRole::printed) {
      continue;
    } else {
      what = fmt::format("the two-term family of the paper, n = {}", problem.n);
    }
    fmt::print("  {:<18} {}\n", r.method, what);
  }
}

// Every NLopt algorithm that can take the problem, beyond the five named methods.
std::string nlopt_line() {
  std::string names;
  for (const auto& m : nlopt_algorithm_methods()) names += (names.empty() ? "" : ", ") + m;
  return "also, by name (not in all): " + names;
}

void print_table(const Problem& problem, const std::vector<MethodResult>& results) {
  fmt::print("case: n = {}, tf = {} s, phi = {} m/s^2, c = {} m, kappa = phi tf^2/c = {}\n",
             problem.n, show(problem.tf), show(problem.phi), show(problem.c), show(kappa(problem)));
  double reference = NAN;
  for (const auto& r : results) {
    if (has_role(r.method, MethodRole::reference) && r.status == Status::ok) reference = r.s_max;
  }
  fmt::print("{:<22} {:<10} {:>17} {:>17} {:>17} {:>10} {:>17} {:>9} {:>10} {:<16} {:>6} {:>9}\n",
             "method", "status", "lambda1", "lambda2", "s_max [m]", "rel.diff", "max|a|/phi",
             "at [s]", "v(tf)[m/s]", "active bound", "iters", "time[ms]");
  for (const auto& r : results) {
    const std::string diff =
        std::isfinite(reference) && std::isfinite(r.s_max)
            ? fmt::format("{:.2e}", (r.s_max - reference) / std::abs(reference))
            : "-";
    fmt::print(
        "{:<22} {:<10} {:>17.10e} {:>17.10e} {:>17.14g} {:>10} {:>17.14g} {:>9.4g} "
        "{:>10.2e} {:<16} {:>6} {:>9.4f}\n",
        r.method, to_string(r.status), r.lambda1, r.lambda2, r.s_max, diff, r.max_accel_ratio,
        r.max_accel_at, r.end_velocity,
        r.active_bound == ActiveBound::unknown ? "-" : to_string(r.active_bound), r.iterations,
        r.wall_time_s * 1e3);
  }
  fmt::print("rel.diff: (s_max - s_max of certified) / s_max of certified\n");
  fmt::print("methods {}\n", nlopt_line());
  print_what_each_answers(problem, results);
  for (const auto& r : results) {
    if (r.status != Status::ok) fmt::print("{}: {}\n", r.method, r.message);
  }
}

int solve(const SolveArgs& args) {
  if (!args.check.on && !args.check.tolerances.empty()) {
    throw InvalidInput("--tolerance '" + args.check.tolerances.front() +
                       "': needs --check (it sets a tolerance of the check)");
  }
  if (!args.check.on && !args.check.registry.empty()) {
    throw InvalidInput("--registry '" + args.check.registry +
                       "': needs --check (it names the check's known findings)");
  }
  SolveRequest request = args.request;
  request.with_reference = args.check.on;  // the comparison needs the case's reference
  const SolvedCase solved = solve_case(request);
  if (args.format == "json") {
    std::cout << solve_to_json(solved.problem, solved.results).dump(2) << "\n";
  } else {
    print_table(solved.problem, solved.results);
  }
  // With --format json stdout stays one JSON document: the verdict goes to stderr.
  if (args.check.on) {
    return check_solved_case(args.check, solved.problem, solved.results,
                             args.format == "json" ? std::cerr : std::cout);
  }
  return exit_code::ok;
}

}  // namespace

void add_solve_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Solve one case with every chosen method and print them side by side");
  cmd->add_option("--n", args->request.n, "polynomial degree, integer >= 3")->required();
  cmd->add_option("--tf", args->request.tf, "final time t_f [s], > 0")->required();
  cmd->add_option("--phi", args->request.phi, "acceleration limit Phi [m/s^2], > 0")->required();
  cmd->add_option("--c", args->request.c, "arc radius c [m], > 0")->required();
  std::string known;
  for (const auto& name : method_names()) known += (known.empty() ? "" : ",") + name;
  cmd->add_option("--method,--methods", args->request.methods,
                  "comma-separated methods, or all (default): " + known);
  cmd->add_option("--format", args->format, "table (for people) or json (the contract)")
      ->check(CLI::IsMember({"table", "json"}));
  add_candidate_option(cmd, args->request.candidates);
  cmd->add_option("--option,-o", args->request.options,
                  "method option override method.key=value (repeatable)");
  add_check_options(cmd, args->check);
  std::string methods_help = "\nMethods:\n";
  for (const auto& m : all_methods())
    methods_help += fmt::format("  {:<15} {}\n", m.name, m.description);
  methods_help += "  " + nlopt_line() + "\n";
  cmd->footer(methods_help);
  cmd->callback([args, &run] { run = [args] { return solve(*args); }; });
}

}  // namespace arcverify::cli

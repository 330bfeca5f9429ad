#include "arcverify/methods/exchange.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/certified_max.hpp"

namespace arcverify {

MethodResult solve_with_exchange(const Problem& problem, const ExchangeOptions& options,
                                 const InnerSolve& solve) {
  try {
    validate(problem);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  MethodResult r;
  Formulation formulation(problem, options.nodes, options.scale_samples);
  std::array<double, 2> start = formulation.start(options.start);
  // Optionally, a first exchange step at the start point: its worst tau (the velocity peak,
  // say, which does not move with the scale of theta2) becomes a node before any solve, which
  // saves a whole re-solve in most cases.
  if (options.start_exchange) {
    const auto at_start = certified_max_accel_ratio(problem.n, formulation.kappa(),
                                                    formulation.to_scaled(start.data()));
    if (!formulation.has_node(at_start.tau)) formulation.add_node(at_start.tau);
  }
  InnerOutcome last;
  AccelMax worst;
  long long rounds = 0;
  std::string exchange_note;
  bool have_point = false;
  while (rounds < options.max_rounds) {
    ++rounds;
    last = solve(formulation, start);
    r.iterations += last.iterations;
    r.evaluations += last.evaluations;
    if (!last.point_usable) break;
    have_point = true;
    worst = certified_max_accel_ratio(problem.n, formulation.kappa(),
                                      formulation.to_scaled(last.y.data()));
    if (worst.ratio <= 1.0 + options.feasibility_tol) break;
    if (formulation.has_node(worst.tau)) {
      exchange_note = "worst point already a node: the solver's own constraint tolerance";
      break;
    }
    if (rounds == options.max_rounds) {
      exchange_note = "violation remains after max_rounds";
      break;
    }
    formulation.add_node(worst.tau);
    start = last.y;
  }
  r.exchange_rounds = rounds;
  r.node_count = formulation.node_count();
  r.message = last.message;
  if (!have_point) {
    r.status = last.status == Status::ok ? Status::failed : last.status;
    clear_numbers(r);
    return r;
  }
  const auto coefficients = unscale(problem, formulation.to_scaled(last.y.data()));
  r.lambda1 = coefficients.lambda1;
  r.lambda2 = coefficients.lambda2;
  fill_derived(problem, r);
  const bool feasible = r.max_accel_ratio <= 1.0 + options.feasibility_tol;
  const bool active = r.max_accel_ratio >= 1.0 - options.active_tol;
  r.status = last.status;
  if (last.judge_point) {
    r.status = feasible && active ? Status::ok : Status::failed;
    r.message += feasible && active ? "; point judged feasible and active by the certified check"
                                    : "; point judged not optimal by the certified check";
  }
  if (r.status == Status::ok && !feasible) {
    r.status = Status::infeasible;
    r.message += fmt::format("; certified max |a|/phi - 1 = {:.3e} > feasibility_tol ({})",
                             r.max_accel_ratio - 1.0, exchange_note);
  } else if (r.status == Status::ok && !active) {
    r.status = Status::failed;
    r.message += fmt::format(
        "; stopped with the constraint inactive (1 - certified max |a|/phi = {:.3g} > "
        "active_tol ({:g})): not an optimum",
        1.0 - r.max_accel_ratio, options.active_tol);
  }
  return r;
}

}  // namespace arcverify

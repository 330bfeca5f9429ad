#include "nlopt_driver.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "adapters.hpp"
#include "arcverify/solver/problem.hpp"
#include "nlopt_algorithms.hpp"
#include "nlopt_callbacks.hpp"

namespace arcverify::detail {
namespace {

// The largest node constraint c_j(x) (0 when a node binds, < 0 when all are slack).
double most_active(const Formulation& f, const std::vector<double>& x, bool two_variables) {
  const std::array<double, 2> y =
      two_variables ? std::array<double, 2>{x[0], x[1]} : f.expand_1d(x[0]);
  double most = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < f.node_count(); ++j) most = std::max(most, f.inequality(j, y.data()));
  return most;
}

nlopt::algorithm algorithm_by_name(const std::string& name) {
  if (const NloptAlgorithm* a = find_nlopt_algorithm(name)) return a->id;
  throw InvalidInput("unknown NLopt algorithm '" + name +
                     "'; those that take this problem: " + algorithms_that_fit());
}

Status to_status(nlopt::result r, bool maxeval_is_normal_stop) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return Status::ok;
    case nlopt::MAXEVAL_REACHED:
      return maxeval_is_normal_stop ? Status::ok : Status::failed;
    case nlopt::MAXTIME_REACHED:
      return Status::timeout;
    default:
      return Status::failed;
  }
}

// The problem on the node set (objective, constraints, bounds from the problem's own scale:
// U bounds theta2*, so y2* <= 1 and y1* in [-1, 0]) and every stopping rule, all from options.
void define_problem(nlopt::opt& opt, bool two_variables, const NloptOptions& o,
                    const Formulation& f, NloptCallback& cb) {
  const unsigned dim = two_variables ? 2 : 1;
  const double box = o.box;
  opt.set_lower_bounds(std::vector<double>(dim, two_variables ? -box : 0.0));
  opt.set_upper_bounds(std::vector<double>(dim, box));
  const std::vector<double> tolerances(f.node_count(), o.constraint_tol);
  if (two_variables) {
    opt.set_min_objective(nlopt_objective_2d, &cb);
    opt.add_equality_constraint(nlopt_equality_2d, &cb, o.constraint_tol);
    opt.add_inequality_mconstraint(nlopt_inequalities_2d, &cb, tolerances);
  } else if (!takes_vector_constraints(*find_nlopt_algorithm(o.algorithm))) {
    opt.set_min_objective(nlopt_objective_1d, &cb);
    cb.nodes.clear();
    for (int j = 0; j < f.node_count(); ++j) cb.nodes.push_back({&cb, j});
    for (auto& ref : cb.nodes)
      opt.add_inequality_constraint(nlopt_inequality_1d_scalar, &ref, o.constraint_tol);
  } else if (o.node_constraints == "max") {
    opt.set_min_objective(nlopt_objective_1d, &cb);
    opt.add_inequality_constraint(nlopt_node_maximum_1d, &cb, o.constraint_tol);
  } else {
    opt.set_min_objective(nlopt_objective_1d, &cb);
    opt.add_inequality_mconstraint(nlopt_inequalities_1d, &cb, tolerances);
  }
  opt.set_ftol_rel(o.ftol_rel);
  opt.set_xtol_rel(o.xtol_rel);
  opt.set_maxeval(o.maxeval);
  opt.set_maxtime(o.max_time_s);
}

// What one algorithm needs beyond the common options, by what it is (nlopt_algorithms.hpp) and
// the options its method carries.
void set_algorithm_options(nlopt::opt& opt, const std::string& algorithm, unsigned dim,
                           const NloptOptions& o) {
  const NloptAlgorithm& a = *find_nlopt_algorithm(algorithm);
  if (o.initial_step) {
    opt.set_initial_step(std::vector<double>(dim, *o.initial_step));
  }
  if (o.inner_maxeval) {
    // The MMA dual subproblem is itself an optimization; with the nodes apart
    // (node_constraints = each) it is degenerate at the switch and, left unbounded, takes
    // seconds.
    opt.set_param("inner_maxeval", static_cast<double>(*o.inner_maxeval));
    opt.set_param("dual_maxeval", static_cast<double>(o.dual_maxeval));
  }
  if (a.needs_local) {
    nlopt::opt local(algorithm_by_name(o.local_algorithm), dim);
    local.set_ftol_rel(o.local_ftol_rel);
    local.set_xtol_rel(o.local_xtol_rel);
    local.set_maxeval(o.maxeval);
    opt.set_local_optimizer(local);
  }
  if (o.seed) {
    // NLopt's generator is global: seed it right before each solve for reproducibility.
    nlopt::srand(static_cast<unsigned long>(*o.seed));
  }
  if (o.population) {
    if (const int population = *o.population; population > 0) {
      opt.set_population(static_cast<unsigned>(population));
    }
  }
}

struct Stop {
  nlopt::result code = nlopt::FAILURE;
  std::string thrown;  // the text of an exception NLopt threw, if any
};

// A stop on roundoff or a failed line search leaves a usable x; a fresh start from there (new
// quasi-Newton model, new penalty) usually gets past it. Up to `restarts` times.
Stop optimize_with_restarts(nlopt::opt& opt, std::vector<double>& x, bool two_variables,
                            const NloptOptions& o, const Formulation& f) {
  Stop stop;
  double value = 0.0;
  const int restarts = o.restarts;
  for (int attempt = 0; attempt <= restarts; ++attempt) {
    stop.thrown.clear();
    try {
      stop.code = opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      stop.code = nlopt::ROUNDOFF_LIMITED;  // x was written before the throw
    } catch (const nlopt::forced_stop&) {
      stop.code = nlopt::FORCED_STOP;
    } catch (const std::exception& e) {
      stop.code = opt.last_optimize_result();
      stop.thrown = e.what();
    }
    if (!std::isfinite(x[0]) || (two_variables && !std::isfinite(x[1]))) break;
    const bool stalled = stop.code == nlopt::ROUNDOFF_LIMITED || stop.code == nlopt::FAILURE;
    // A stop with every node constraint clearly inactive is a stall, not an optimum: at the
    // optimum of this problem some node binds.
    if (!stalled && most_active(f, x, two_variables) >= -o.restart_inactive) break;
  }
  return stop;
}

// `stopped`, where given, receives NLopt's own result code (FAILURE if it never ran).
InnerOutcome solve_once(const NloptShape& shape, const NloptOptions& o, const Formulation& f,
                        const std::array<double, 2>& start, nlopt::result* stopped = nullptr) {
  InnerOutcome out;
  NloptCallback cb{&f, 0, {}};
  const bool two_variables = shape.form == NloptForm::two_variables;
  const unsigned dim = two_variables ? 2 : 1;
  std::vector<double> x =
      two_variables ? std::vector<double>{start[0], start[1]} : std::vector<double>{start[1]};
  Stop stop;
  try {
    const std::string algorithm = o.algorithm;
    nlopt::opt opt(algorithm_by_name(algorithm), dim);
    define_problem(opt, two_variables, o, f, cb);
    set_algorithm_options(opt, algorithm, dim, o);
    stop = optimize_with_restarts(opt, x, two_variables, o, f);
  } catch (const InvalidInput&) {
    throw;  // a bad option value is bad input, not a solver failure
  } catch (const std::exception& e) {
    out.status = Status::failed;
    out.message = std::string("NLopt setup failed: ") + e.what();
    return out;
  }
  const nlopt::result code = stop.code;
  if (stopped) *stopped = code;
  out.status = to_status(code, shape.maxeval_is_normal_stop);
  out.message = std::string("NLopt: ") + nlopt_result_to_string(static_cast<nlopt_result>(code));
  if (!stop.thrown.empty()) out.message += " (" + stop.thrown + ")";
  out.evaluations = cb.evaluations;
  out.iterations = cb.evaluations;  // NLopt counts no iterations of its own
  const bool finite = std::isfinite(x[0]) && (!two_variables || std::isfinite(x[1]));
  out.point_usable = finite && code != nlopt::INVALID_ARGS && code != nlopt::OUT_OF_MEMORY;
  out.y = two_variables ? std::array<double, 2>{x[0], x[1]} : f.expand_1d(x[0]);
  out.judge_point = code == nlopt::ROUNDOFF_LIMITED || code == nlopt::FAILURE;
  return out;
}

}  // namespace

bool has_option(const Options& o, std::string_view key) {
  return std::any_of(o.begin(), o.end(), [&](const auto& kv) { return kv.first == key; });
}

std::string nlopt_version() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
}

// With the nodes as one maximum, MMA's convex model of one node underestimates the next where
// the maximum changes node; if that happens right at the optimum it creeps there (6 of 1,010
// random cases: within 2e-9, but out of evaluations). From that point, the nodes apart finish
// it in a few dozen evaluations; their degenerate dual (the switch) is not met on these cases.
InnerOutcome nlopt_inner_solve(const NloptShape& shape, const NloptOptions& o, const Formulation& f,
                               const std::array<double, 2>& start) {
  nlopt::result code = nlopt::FAILURE;
  InnerOutcome first = solve_once(shape, o, f, start, &code);
  const bool as_maximum = o.node_constraints == "max";
  if (!as_maximum || !first.point_usable || code != nlopt::MAXEVAL_REACHED) {
    return first;
  }
  NloptOptions apart = o;
  apart.node_constraints = "each";
  InnerOutcome second = solve_once(shape, apart, f, first.y);
  second.evaluations += first.evaluations;
  second.iterations += first.iterations;
  second.message += " (after MAXEVAL_REACHED with the nodes as one maximum)";
  return second;
}

}  // namespace arcverify::detail

// NLopt adapters: the shared formulation, in its two-variable form (with the equality) or its
// one-variable form (equality eliminated), for several algorithms. They only translate.
#include <nlopt.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "adapters.hpp"
#include "arcverify/methods/exchange.hpp"
#include "nlopt_algorithms.hpp"

namespace arcverify::detail {
namespace {

enum class Form { two_variables, one_variable };

struct Callback;
// One node constraint on its own, for algorithms that take no vector constraint (GN_AGS).
struct NodeRef {
  Callback* cb;
  int node;
};

struct Callback {
  const Formulation* f;
  long long evaluations = 0;
  std::vector<NodeRef> nodes;  // kept alive for NLopt while it runs
};

// Callbacks only do arithmetic on valid data: nothing in them can throw through NLopt's C code.
double objective_2d(unsigned, const double* y, double* grad, void* data) {
  auto* cb = static_cast<Callback*>(data);
  ++cb->evaluations;
  if (grad) {
    const auto g = cb->f->objective_gradient();
    grad[0] = g[0];
    grad[1] = g[1];
  }
  return cb->f->objective(y);
}

double equality_2d(unsigned, const double* y, double* grad, void* data) {
  auto* cb = static_cast<Callback*>(data);
  if (grad) {
    const auto g = cb->f->equality_gradient();
    grad[0] = g[0];
    grad[1] = g[1];
  }
  return cb->f->equality(y);
}

void inequalities_2d(unsigned m, double* result, unsigned, const double* y, double* grad,
                     void* data) {
  auto* cb = static_cast<Callback*>(data);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = cb->f->inequality(static_cast<int>(j), y);
    if (grad) {
      const auto g = cb->f->inequality_gradient(static_cast<int>(j), y);
      grad[2 * static_cast<std::size_t>(j)] = g[0];
      grad[2 * static_cast<std::size_t>(j) + 1] = g[1];
    }
  }
}

double inequality_1d_scalar(unsigned, const double* y, double* grad, void* data) {
  const auto* ref = static_cast<NodeRef*>(data);
  if (grad) grad[0] = ref->cb->f->inequality_1d_derivative(ref->node, y[0]);
  return ref->cb->f->inequality_1d(ref->node, y[0]);
}

double objective_1d(unsigned, const double* y, double* grad, void* data) {
  ++static_cast<Callback*>(data)->evaluations;
  if (grad) grad[0] = -1.0;
  return -y[0];
}

void inequalities_1d(unsigned m, double* result, unsigned, const double* y, double* grad,
                     void* data) {
  auto* cb = static_cast<Callback*>(data);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = cb->f->inequality_1d(static_cast<int>(j), y[0]);
    if (grad) grad[j] = cb->f->inequality_1d_derivative(static_cast<int>(j), y[0]);
  }
}

// The node constraints of the one-variable form as one: their maximum. Every c_j is convex and
// increasing in y > 0, so max_j c_j <= 0 is the same feasible set (y up to the smallest root)
// and the maximum is convex too; its derivative is that of the node attaining it. MMA needs
// this at the switch, where two nodes bind at the same y: with them apart, its dual subproblem
// is degenerate (only the multipliers' sum is determined) and takes seconds a case.
double node_maximum_1d(unsigned, const double* y, double* grad, void* data) {
  const auto* cb = static_cast<Callback*>(data);
  int at = 0;
  double most = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < cb->f->node_count(); ++j) {
    if (const double c = cb->f->inequality_1d(j, y[0]); c > most) most = c, at = j;
  }
  if (grad) grad[0] = cb->f->inequality_1d_derivative(at, y[0]);
  return most;
}

bool has_key(const Options& o, std::string_view key) {
  return std::any_of(o.begin(), o.end(), [&](const auto& kv) { return kv.first == key; });
}

// The largest node constraint c_j(x) (0 when a node binds, < 0 when all are slack).
double most_active(const Formulation& f, const std::vector<double>& x, bool two) {
  const std::array<double, 2> y = two ? std::array<double, 2>{x[0], x[1]} : f.expand_1d(x[0]);
  double most = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < f.node_count(); ++j) most = std::max(most, f.inequality(j, y.data()));
  return most;
}

struct AlgorithmSpec {
  const char* method;
  const char* description;
  Form form;
  bool maxeval_is_normal_stop;  // a global stochastic method stops by its evaluation budget
};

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
void define_problem(nlopt::opt& opt, bool two, const Options& o, const Formulation& f,
                    Callback& cb) {
  const unsigned dim = two ? 2 : 1;
  const double box = option_double(o, "box");
  opt.set_lower_bounds(std::vector<double>(dim, two ? -box : 0.0));
  opt.set_upper_bounds(std::vector<double>(dim, box));
  const std::vector<double> tolerances(f.node_count(), option_double(o, "constraint_tol"));
  if (two) {
    opt.set_min_objective(objective_2d, &cb);
    opt.add_equality_constraint(equality_2d, &cb, option_double(o, "constraint_tol"));
    opt.add_inequality_mconstraint(inequalities_2d, &cb, tolerances);
  } else if (!takes_vector_constraints(*find_nlopt_algorithm(option_string(o, "algorithm")))) {
    opt.set_min_objective(objective_1d, &cb);
    cb.nodes.clear();
    for (int j = 0; j < f.node_count(); ++j) cb.nodes.push_back({&cb, j});
    for (auto& ref : cb.nodes)
      opt.add_inequality_constraint(inequality_1d_scalar, &ref, option_double(o, "constraint_tol"));
  } else if (has_key(o, "node_constraints") && option_string(o, "node_constraints") == "max") {
    opt.set_min_objective(objective_1d, &cb);
    opt.add_inequality_constraint(node_maximum_1d, &cb, option_double(o, "constraint_tol"));
  } else {
    opt.set_min_objective(objective_1d, &cb);
    opt.add_inequality_mconstraint(inequalities_1d, &cb, tolerances);
  }
  opt.set_ftol_rel(option_double(o, "ftol_rel"));
  opt.set_xtol_rel(option_double(o, "xtol_rel"));
  opt.set_maxeval(static_cast<int>(option_int(o, "maxeval")));
  opt.set_maxtime(option_double(o, "max_time_s"));
}

// What one algorithm needs beyond the common options, by what it is (nlopt_algorithms.hpp) and
// the options its method carries.
void set_algorithm_options(nlopt::opt& opt, const std::string& algorithm, unsigned dim,
                           const Options& o) {
  const NloptAlgorithm& a = *find_nlopt_algorithm(algorithm);
  if (has_key(o, "initial_step")) {
    opt.set_initial_step(std::vector<double>(dim, option_double(o, "initial_step")));
  }
  if (has_key(o, "inner_maxeval")) {
    // The MMA dual subproblem is itself an optimization; with the nodes apart
    // (node_constraints = each) it is degenerate at the switch and, left unbounded, takes
    // seconds.
    opt.set_param("inner_maxeval", static_cast<double>(option_int(o, "inner_maxeval")));
    opt.set_param("dual_maxeval", static_cast<double>(option_int(o, "dual_maxeval")));
  }
  if (a.needs_local) {
    nlopt::opt local(algorithm_by_name(option_string(o, "local_algorithm")), dim);
    local.set_ftol_rel(option_double(o, "local_ftol_rel"));
    local.set_xtol_rel(option_double(o, "local_xtol_rel"));
    local.set_maxeval(static_cast<int>(option_int(o, "maxeval")));
    opt.set_local_optimizer(local);
  }
  if (has_key(o, "seed")) {
    // NLopt's generator is global: seed it right before each solve for reproducibility.
    nlopt::srand(static_cast<unsigned long>(option_int(o, "seed")));
  }
  if (has_key(o, "population")) {
    if (const long long population = option_int(o, "population"); population > 0) {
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
Stop optimize_with_restarts(nlopt::opt& opt, std::vector<double>& x, bool two, const Options& o,
                            const Formulation& f) {
  Stop stop;
  double value = 0.0;
  const long long restarts = option_int(o, "restarts");
  for (long long attempt = 0; attempt <= restarts; ++attempt) {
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
    if (!std::isfinite(x[0]) || (two && !std::isfinite(x[1]))) break;
    const bool stalled = stop.code == nlopt::ROUNDOFF_LIMITED || stop.code == nlopt::FAILURE;
    // A stop with every node constraint clearly inactive is a stall, not an optimum: at the
    // optimum of this problem some node binds.
    if (!stalled && most_active(f, x, two) >= -option_double(o, "restart_inactive")) break;
  }
  return stop;
}

// `stopped`, where given, receives NLopt's own result code (FAILURE if it never ran).
InnerOutcome solve_once(const AlgorithmSpec& spec, const Options& o, const Formulation& f,
                        const std::array<double, 2>& start, nlopt::result* stopped = nullptr) {
  InnerOutcome out;
  Callback cb{&f, 0, {}};
  const bool two = spec.form == Form::two_variables;
  const unsigned dim = two ? 2 : 1;
  std::vector<double> x =
      two ? std::vector<double>{start[0], start[1]} : std::vector<double>{start[1]};
  Stop stop;
  try {
    const std::string algorithm = option_string(o, "algorithm");
    nlopt::opt opt(algorithm_by_name(algorithm), dim);
    define_problem(opt, two, o, f, cb);
    set_algorithm_options(opt, algorithm, dim, o);
    stop = optimize_with_restarts(opt, x, two, o, f);
  } catch (const InvalidInput&) {
    throw;  // a bad option value is bad input, not a solver failure
  } catch (const std::exception& e) {
    out.status = Status::failed;
    out.message = std::string("NLopt setup failed: ") + e.what();
    return out;
  }
  const nlopt::result code = stop.code;
  if (stopped) *stopped = code;
  out.status = to_status(code, spec.maxeval_is_normal_stop);
  out.message = std::string("NLopt: ") + nlopt_result_to_string(static_cast<nlopt_result>(code));
  if (!stop.thrown.empty()) out.message += " (" + stop.thrown + ")";
  out.evaluations = cb.evaluations;
  out.iterations = cb.evaluations;  // NLopt counts no iterations of its own
  const bool finite = std::isfinite(x[0]) && (!two || std::isfinite(x[1]));
  out.point_usable = finite && code != nlopt::INVALID_ARGS && code != nlopt::OUT_OF_MEMORY;
  out.y = two ? std::array<double, 2>{x[0], x[1]} : f.expand_1d(x[0]);
  out.judge_point = code == nlopt::ROUNDOFF_LIMITED || code == nlopt::FAILURE;
  return out;
}

// With the nodes as one maximum, MMA's convex model of one node underestimates the next where
// the maximum changes node; if that happens right at the optimum it creeps there (6 of 1,010
// random cases: within 2e-9, but out of evaluations). From that point, the nodes apart finish
// it in a few dozen evaluations; their degenerate dual (the switch) is not met on these cases.
InnerOutcome solve_once_or_apart(const AlgorithmSpec& spec, const Options& o, const Formulation& f,
                                 const std::array<double, 2>& start) {
  nlopt::result code = nlopt::FAILURE;
  InnerOutcome first = solve_once(spec, o, f, start, &code);
  const bool as_maximum =
      has_key(o, "node_constraints") && option_string(o, "node_constraints") == "max";
  if (!as_maximum || !first.point_usable || code != nlopt::MAXEVAL_REACHED) {
    return first;
  }
  Options apart = o;
  for (auto& [key, value] : apart) {
    if (key == "node_constraints") value = std::string("each");
  }
  InnerOutcome second = solve_once(spec, apart, f, first.y);
  second.evaluations += first.evaluations;
  second.iterations += first.iterations;
  second.message += " (after MAXEVAL_REACHED with the nodes as one maximum)";
  return second;
}

// The algorithms a method may be switched to: those whose own options (set_algorithm_options)
// the method carries, and that take the constraints of its form (MMA and CCSA: no equality).
struct AlgorithmNeeds {
  const char* name;
  std::vector<const char*> keys;
  bool takes_equality;
};
const std::vector<AlgorithmNeeds>& algorithm_needs() {
  static const std::vector<AlgorithmNeeds> table{
      {"LD_SLSQP", {}, true},
      {"LN_COBYLA", {"initial_step"}, true},
      {"LD_MMA", {"inner_maxeval", "dual_maxeval", "node_constraints"}, false},
      {"LD_CCSAQ", {"inner_maxeval", "dual_maxeval", "node_constraints"}, false},
      {"AUGLAG", {"local_algorithm", "local_ftol_rel", "local_xtol_rel"}, true},
      {"GN_ISRES", {"seed", "population"}, true}};
  return table;
}

// Every NLopt method's options but the algorithm's name.
void check_common_options(const Options& o) {
  check_exchange_options(o);
  for (const char* key : {"constraint_tol", "ftol_rel", "xtol_rel", "local_ftol_rel",
                          "local_xtol_rel", "restart_inactive"}) {
    if (has_key(o, key)) require_between(o, key, 0.0, 1.0);
  }
  for (const char* key : {"max_time_s", "box", "initial_step"}) {
    if (has_key(o, key)) require_between(o, key, DBL_MIN, 1e20);
  }
  require_int_at_least(o, "maxeval", 1);
  require_between(o, "restarts", 0, 1000);
  for (const char* key :
       {"inner_maxeval", "dual_maxeval", "population", "seed", "population_up_to_degree"}) {
    if (has_key(o, key)) require_int_at_least(o, key, 0);
  }
  if (has_key(o, "node_constraints")) require_one_of(o, "node_constraints", {"max", "each"});
}

std::function<void(const Options&)> options_check(Form form) {
  return [form](const Options& o) {
    std::vector<std::string> allowed;
    for (const auto& a : algorithm_needs()) {
      const bool carried = std::all_of(a.keys.begin(), a.keys.end(),
                                       [&](const char* key) { return has_key(o, key); });
      if (carried && (a.takes_equality || form == Form::one_variable)) allowed.emplace_back(a.name);
    }
    require_one_of(o, "algorithm", allowed);
    if (has_key(o, "local_algorithm")) {
      require_one_of(o, "local_algorithm", {"LD_LBFGS", "LD_SLSQP", "LD_MMA", "LD_CCSAQ"});
    }
    check_common_options(o);
  };
}

// ISRES's population of 25 (not NLopt's 20 (n + 1) = 40) spends the same evaluations in more
// generations: 30 % faster on the default grid and as accurate. At high degree it ends more
// often with every node slack: on n = 24, 28, ..., 60 at 19 kappa each, 25 failed 28 of 95 cases
// from n = 40 up and none below, NLopt's 10. So above population_up_to_degree (36, the last
// degree measured clean) the population is NLopt's.
Options population_for_degree(const Options& o, int n) {
  if (!has_key(o, "population_up_to_degree") || n <= option_int(o, "population_up_to_degree")) {
    return o;
  }
  Options wider = o;
  for (auto& [key, value] : wider) {
    if (key == "population") value = 0LL;
  }
  return wider;
}

// One NLopt method: its exchange options (the shared defaults with its departures), then the
// restart options, then the algorithm's own.
MethodSpec make_method(const AlgorithmSpec& spec, MethodTolerance tolerance,
                       const ExchangeOptions& exchange, Options algorithm_options) {
  // A stochastic global method is not restarted: its budget is its stop.
  const long long restarts = spec.maxeval_is_normal_stop ? 0 : 3;
  Options defaults = exchange_option_list(exchange);
  defaults.emplace_back("restarts", restarts);
  defaults.emplace_back("restart_inactive", 1e-6);
  for (auto& option : algorithm_options) defaults.push_back(std::move(option));
  return {spec.method,
          spec.description,
          MethodRole::optimizer,
          tolerance,
          defaults,
          [spec](const Problem& p, const Options& given) {
            const Options o = population_for_degree(given, p.n);
            return solve_with_exchange(p, exchange_options_from(o),
                                       [&](const Formulation& f, const auto& start) {
                                         return solve_once_or_apart(spec, o, f, start);
                                       });
          },
          options_check(spec.form),
          std::nullopt};
}

// The shared exchange defaults with a method's own feasibility and activity tests: each stops
// on its own criterion, so each certifies against what it can reach.
ExchangeOptions judged_at(double feasibility_tol, double active_tol) {
  ExchangeOptions e;
  e.feasibility_tol = feasibility_tol;
  e.active_tol = active_tol;
  return e;
}

// The family an nlopt:NAME method is judged like: the named method of the same kind.
struct Family {
  MethodTolerance tolerance;
  ExchangeOptions exchange;
};

Family family_of(const NloptAlgorithm& a) {
  if (a.global) return {tol::method::nlopt_isres, judged_at(1e-6, 1e-2)};
  if (a.needs_local) return {tol::method::nlopt_auglag, judged_at(1e-8, 1e-8)};
  if (a.id == nlopt::LD_SLSQP) return {tol::method::nlopt_slsqp, judged_at(1e-10, 1e-9)};
  if (!a.gradient) return {tol::method::nlopt_cobyla, judged_at(1e-8, 1e-8)};
  return {tol::method::nlopt_mma, judged_at(1e-7, 1e-7)};
}

// The options an algorithm of this kind needs (set_algorithm_options reads them).
Options algorithm_defaults(const NloptAlgorithm& a) {
  Options o = {{"algorithm", std::string(a.name)},
               {"constraint_tol", a.gradient ? 1e-14 : 0.0},
               {"ftol_rel", 1e-15},
               {"xtol_rel", 1e-14},
               {"maxeval", a.global        ? 4000LL
                           : a.needs_local ? 20000LL
                                           : 2000LL},
               {"max_time_s", 10.0},
               {"box", 2.0}};
  if (!a.gradient && !a.global && !a.needs_local) o.emplace_back("initial_step", 0.1);
  if (a.id == nlopt::LD_MMA || a.id == nlopt::LD_CCSAQ) {
    o.emplace_back("inner_maxeval", 0LL);
    o.emplace_back("dual_maxeval", 100000LL);
    o.emplace_back("node_constraints", std::string("max"));
  }
  if (a.needs_local) {
    const char* local = a.local_needs_inequality ? (a.gradient ? "LD_SLSQP" : "LN_COBYLA")
                                                 : (a.gradient ? "LD_SLSQP" : "LN_BOBYQA");
    o.emplace_back("local_algorithm", std::string(local));
    o.emplace_back("local_ftol_rel", 1e-14);
    o.emplace_back("local_xtol_rel", 1e-13);
  }
  if (a.global) o.emplace_back("seed", 20261214LL);
  if (a.id == nlopt::GN_ISRES) o.emplace_back("population", 0LL);
  return o;
}

}  // namespace

std::string nlopt_version() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
}

std::vector<std::string> nlopt_algorithm_method_names() {
  std::vector<std::string> out;
  for (const auto& a : nlopt_algorithms())
    if (takes_this_problem(a)) out.push_back(std::string("nlopt:") + a.name);
  return out;
}

bool is_nlopt_algorithm_method(std::string_view method) {
  return method.rfind("nlopt:", 0) == 0;
}

MethodSpec nlopt_algorithm_method(const std::string& method) {
  const std::string name = method.substr(6);
  const NloptAlgorithm* a = find_nlopt_algorithm(name);
  if (!a) {
    throw InvalidInput("method " + method + ": NLopt has no algorithm '" + name +
                       "'; those that take this problem: " + algorithms_that_fit());
  }
  if (!compiled_in(*a)) {
    throw InvalidInput("method " + method + ": this NLopt (" + nlopt_version() +
                       ") was built without " + name +
                       "; those that take this problem: " + algorithms_that_fit());
  }
  if (!takes_this_problem(*a)) {
    throw InvalidInput(
        "method " + method + ": NLopt's " + name +
        " takes no nonlinear inequality constraint, and this problem's |a| <= Phi "
        "is one; those that can: " +
        algorithms_that_fit() +
        " (or inside AUGLAG: --method nlopt:AUGLAG -o nlopt:AUGLAG.local_algorithm=" + name + ")");
  }
  // Two variables with the equality only where a gradient method takes equalities itself
  // (SLSQP); elsewhere the equality is eliminated exactly, which every other algorithm handles
  // better than a penalized (AUGLAG) or sampled (ISRES, COBYLA) equality: measured, README.
  const Form form =
      a->equality && a->gradient && !a->needs_local ? Form::two_variables : Form::one_variable;
  const Family family = family_of(*a);
  MethodSpec spec = make_method({"", "", form, a->global}, family.tolerance, family.exchange,
                                algorithm_defaults(*a));
  spec.name = method;
  spec.description = std::string("NLopt ") + name + ", " +
                     (form == Form::two_variables ? "two variables with the equality"
                                                  : "one variable after eliminating lambda1") +
                     (a->needs_local ? ", local optimizer by option local_algorithm" : "");
  const bool local_inequality = a->local_needs_inequality;
  spec.check = [local_inequality, name](const Options& o) {
    require_one_of(o, "algorithm", {name});  // the method is its algorithm
    if (has_key(o, "local_algorithm"))
      require_one_of(o, "local_algorithm", local_algorithms(local_inequality));
    check_common_options(o);
  };
  return spec;
}

std::vector<MethodSpec> nlopt_methods() {
  std::vector<MethodSpec> methods;
  methods.push_back(make_method({"nlopt_slsqp", "NLopt LD_SLSQP, two variables with the equality",
                                 Form::two_variables, false},
                                tol::method::nlopt_slsqp, judged_at(1e-10, 1e-9),
                                {{"algorithm", std::string("LD_SLSQP")},
                                 {"constraint_tol", 1e-14},
                                 {"ftol_rel", 1e-15},
                                 {"xtol_rel", 1e-14},
                                 {"maxeval", 1000LL},
                                 {"max_time_s", 10.0},
                                 {"box", 2.0}}));
  methods.push_back(make_method(
      {"nlopt_cobyla", "NLopt LN_COBYLA (derivative-free), one variable after eliminating lambda1",
       Form::one_variable, false},
      tol::method::nlopt_cobyla, judged_at(1e-8, 1e-8),
      {{"algorithm", std::string("LN_COBYLA")},
       {"constraint_tol", 0.0},
       {"ftol_rel", 1e-15},
       {"xtol_rel", 1e-13},
       {"maxeval", 2000LL},
       {"max_time_s", 10.0},
       {"box", 2.0},
       {"initial_step", 0.1}}));
  methods.push_back(
      make_method({"nlopt_mma", "NLopt LD_MMA, one variable after eliminating lambda1",
                   Form::one_variable, false},
                  tol::method::nlopt_mma, judged_at(1e-7, 1e-7),
                  {{"algorithm", std::string("LD_MMA")},
                   {"constraint_tol", 1e-14},
                   {"ftol_rel", 1e-15},
                   {"xtol_rel", 1e-14},
                   {"maxeval", 2000LL},
                   {"max_time_s", 10.0},
                   {"box", 2.0},
                   {"inner_maxeval", 0LL},
                   {"dual_maxeval", 100000LL},
                   {"node_constraints", std::string("max")}}));
  methods.push_back(make_method(
      {"nlopt_auglag", "NLopt AUGLAG with LD_LBFGS, one variable after eliminating lambda1",
       Form::one_variable, false},
      tol::method::nlopt_auglag, judged_at(1e-8, 1e-8),
      {{"algorithm", std::string("AUGLAG")},
       {"local_algorithm", std::string("LD_LBFGS")},
       {"constraint_tol", 1e-12},
       {"ftol_rel", 1e-14},
       {"xtol_rel", 1e-13},
       {"local_ftol_rel", 1e-14},
       {"local_xtol_rel", 1e-13},
       {"maxeval", 20000LL},
       {"max_time_s", 10.0},
       {"box", 2.0}}));
  methods.push_back(
      make_method({"nlopt_isres", "NLopt GN_ISRES (global, stochastic, seeded), one variable",
                   Form::one_variable, true},
                  tol::method::nlopt_isres, judged_at(1e-6, 1e-2),
                  {{"algorithm", std::string("GN_ISRES")},
                   {"constraint_tol", 0.0},
                   {"ftol_rel", 1e-14},
                   {"xtol_rel", 1e-12},
                   {"maxeval", 4000LL},
                   {"max_time_s", 10.0},
                   {"box", 2.0},
                   {"seed", 20261214LL},
                   // Not NLopt's 20 (n + 1) = 40: the same evaluations in more generations,
                   // 30 % less time and a smaller worst error (README, measured); NLopt's
                   // above degree 36 (population_for_degree).
                   {"population", 25LL},
                   {"population_up_to_degree", 36LL}}));
  return methods;
}

}  // namespace arcverify::detail

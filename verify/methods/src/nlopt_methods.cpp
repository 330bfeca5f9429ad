// NLopt's methods: the named ones (nlopt_slsqp, nlopt_cobyla, nlopt_mma, nlopt_auglag,
// nlopt_isres) and nlopt:NAME for any algorithm that takes the problem, each with its
// formulation, its options with their defaults and checks, its tolerance and exchange tests.
// The solve itself is nlopt_driver.hpp's.
#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters.hpp"
#include "arcverify/methods/exchange.hpp"
#include "nlopt_algorithms.hpp"
#include "nlopt_driver.hpp"

namespace arcverify::detail {
namespace {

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

// A row bound to an optional field: set where the method carries the option.
template <class T>
OptionField<NloptOptions> optional_option(const char* key, std::optional<T> NloptOptions::*member,
                                          double min, double max, const char* meaning) {
  OptionField<NloptOptions> f;
  f.row.key = key;
  f.row.min = min;
  f.row.max = max;
  f.row.meaning = meaning;
  f.set = [member](NloptOptions& s, const OptionValue& v) {
    T value{};
    if (!from_option_value(value, v)) return false;
    s.*member = value;
    return true;
  };
  return f;
}

// Every option an NLopt method may carry but the exchange's: its allowed range or values and
// meaning (NLopt's own domains, so that a bad value is refused before a run), bound to
// NloptOptions. The defaults are each method's; the allowed algorithms too (allowed_algorithms).
const std::vector<OptionField<NloptOptions>>& nlopt_fields() {
  using N = NloptOptions;
  static const std::vector<OptionField<N>> fields = [] {
    std::vector<OptionField<N>> f{
        number_option("restarts", &N::restarts, 0, 1000,
                      "fresh starts from a stalled point at most"),
        number_option("restart_inactive", &N::restart_inactive, 0.0, 1.0,
                      "a stop with every node constraint below -restart_inactive is a stall [-]"),
        choice_option("algorithm", &N::algorithm, {},
                      "the NLopt algorithm (one that takes this method's options)"),
        choice_option("local_algorithm", &N::local_algorithm,
                      {"LD_LBFGS", "LD_SLSQP", "LD_MMA", "LD_CCSAQ"}, "AUGLAG's local optimizer"),
        number_option("constraint_tol", &N::constraint_tol, 0.0, 1.0,
                      "NLopt's tolerance of each constraint [-]"),
        number_option("ftol_rel", &N::ftol_rel, 0.0, 1.0, "NLopt's ftol_rel [-]"),
        number_option("xtol_rel", &N::xtol_rel, 0.0, 1.0, "NLopt's xtol_rel [-]"),
        number_option("local_ftol_rel", &N::local_ftol_rel, 0.0, 1.0,
                      "the local optimizer's ftol_rel [-]"),
        number_option("local_xtol_rel", &N::local_xtol_rel, 0.0, 1.0,
                      "the local optimizer's xtol_rel [-]"),
        number_option("maxeval", &N::maxeval, 1, INT_MAX,
                      "NLopt's maxeval per solve (the local optimizer's too)"),
        number_option("max_time_s", &N::max_time_s, DBL_MIN, 1e20, "NLopt's maxtime per solve [s]"),
        number_option("box", &N::box, DBL_MIN, 1e20,
                      "bounds of the scaled variables: [0, box], [-box, box] for two [-]"),
        optional_option("initial_step", &N::initial_step, DBL_MIN, 1e20,
                        "NLopt's initial step of a derivative-free method [-]"),
        optional_option("inner_maxeval", &N::inner_maxeval, 0, INT_MAX,
                        "MMA's inner iterations (0: unlimited)"),
        number_option("dual_maxeval", &N::dual_maxeval, 0, INT_MAX,
                      "MMA's dual subproblem's evaluations"),
        optional_option<std::string>("node_constraints", &N::node_constraints, 0, 0,
                                     "the nodes as one constraint, their maximum, or each apart"),
        optional_option("seed", &N::seed, 0, INT_MAX,
                        "nlopt::srand before every solve of a global method"),
        optional_option("population", &N::population, 0, INT_MAX,
                        "ISRES's population (0: NLopt's 20 (n + 1))"),
        optional_option("population_up_to_degree", &N::population_up_to_degree, 0, INT_MAX,
                        "above this degree n the population is NLopt's (population_for_degree)")};
    // node_constraints is a string: its row allows values, not a range.
    f[15].row.min = -HUGE_VAL;
    f[15].row.max = HUGE_VAL;
    f[15].row.allowed = {"max", "each"};
    return f;
  }();
  return fields;
}

// A method's table: the exchange's rows, then each of `defaults` as a row of nlopt_fields() with
// its value, the algorithm's row allowing `algorithms` and, where given, the local algorithm's
// `local`.
OptionTable nlopt_table(const ExchangeOptions& exchange, const Options& defaults,
                        const std::vector<std::string>& algorithms,
                        const std::vector<std::string>& local) {
  OptionTable table = exchange_option_table(exchange);
  for (const auto& option : defaults) {
    const auto& [key, value] = option;
    const auto& fields = nlopt_fields();
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [&](const auto& f) { return f.row.key == option.first; });
    if (field == fields.end())
      throw std::logic_error("NLopt option '" + key + "' has no row in nlopt_fields");
    table.push_back(field->row);
    table.back().value = value;
    if (key == "algorithm") table.back().allowed = algorithms;
    if (key == "local_algorithm" && !local.empty()) table.back().allowed = local;
  }
  return table;
}

// The algorithms a method whose options are `carried` may be switched to.
std::vector<std::string> allowed_algorithms(const Options& carried, NloptForm form) {
  std::vector<std::string> allowed;
  for (const auto& a : algorithm_needs()) {
    const bool has_all = std::all_of(a.keys.begin(), a.keys.end(),
                                     [&](const char* key) { return has_option(carried, key); });
    if (has_all && (a.takes_equality || form == NloptForm::one_variable))
      allowed.emplace_back(a.name);
  }
  return allowed;
}

// ISRES's population of 25 (not NLopt's 20 (n + 1) = 40) spends the same evaluations in more
// generations, chosen on the default grid's time and worst error. At high degree it ends more
// often with every node slack, so above population_up_to_degree (the last degree where it
// stayed clean) the population is NLopt's. The figures behind both: docs/performance.md.
void population_for_degree(NloptOptions& o, int n) {
  if (o.population_up_to_degree && n > *o.population_up_to_degree) o.population = 0;
}

// One NLopt method: its exchange options (the shared defaults with its departures), then the
// restart options, then the algorithm's own.
// `algorithms` and `local`: the allowed algorithm and local optimizer where the method fixes them
// (nlopt:NAME); empty: any its options fit.
MethodSpec make_method(const NloptShape& shape, MethodTolerance tolerance,
                       const ExchangeOptions& exchange, Options algorithm_options,
                       std::vector<std::string> algorithms = {},
                       const std::vector<std::string>& local = {}) {
  // A stochastic global method is not restarted: its budget is its stop.
  const long long restarts = shape.maxeval_is_normal_stop ? 0 : 3;
  Options defaults{{"restarts", restarts}, {"restart_inactive", 1e-6}};
  for (auto& option : algorithm_options) defaults.push_back(std::move(option));
  if (algorithms.empty()) algorithms = allowed_algorithms(defaults, shape.form);
  return {shape.method,
          shape.description,
          MethodRole::optimizer,
          tolerance,
          nlopt_table(exchange, defaults, algorithms, local),
          [shape](const Problem& p, const Options& given) {
            NloptOptions o = nlopt_options_from(given);
            population_for_degree(o, p.n);
            return solve_with_exchange(p, exchange_options_from(given),
                                       [&](const Formulation& f, const auto& start) {
                                         return nlopt_inner_solve(shape, o, f, start);
                                       });
          },
          std::nullopt};
}

// The shared exchange defaults with a method's own feasibility and activity tests: each stops
// on its own criterion, so each certifies against what it can reach.
ExchangeOptions exchange_with_tolerances(double feasibility_tol, double active_tol) {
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
  if (a.global) return {tol::method::nlopt_isres, exchange_with_tolerances(1e-6, 1e-2)};
  if (a.needs_local) return {tol::method::nlopt_auglag, exchange_with_tolerances(1e-8, 1e-8)};
  if (a.id == nlopt::LD_SLSQP)
    return {tol::method::nlopt_slsqp, exchange_with_tolerances(1e-10, 1e-9)};
  if (!a.gradient) return {tol::method::nlopt_cobyla, exchange_with_tolerances(1e-8, 1e-8)};
  return {tol::method::nlopt_mma, exchange_with_tolerances(1e-7, 1e-7)};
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

// Each option the set carries, into its field; the exchange's are exchange_options_from's.
NloptOptions nlopt_options_from(const Options& o) {
  NloptOptions s;
  for (const auto& f : nlopt_fields()) {
    const auto it =
        std::find_if(o.begin(), o.end(), [&](const auto& kv) { return kv.first == f.row.key; });
    if (it != o.end() && !f.set(s, it->second))
      throw std::logic_error("NLopt option '" + f.row.key + "' of another type");
  }
  return s;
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
  // better than a penalized (AUGLAG) or sampled (ISRES, COBYLA) equality (docs/design.md §2.8).
  const NloptForm form = a->equality && a->gradient && !a->needs_local ? NloptForm::two_variables
                                                                       : NloptForm::one_variable;
  const Family family = family_of(*a);
  // The method is its algorithm; its local optimizer one that takes its constraints.
  MethodSpec spec =
      make_method({"", "", form, a->global}, family.tolerance, family.exchange,
                  algorithm_defaults(*a), {name}, local_algorithms(a->local_needs_inequality));
  spec.name = method;
  spec.description = std::string("NLopt ") + name + ", " +
                     (form == NloptForm::two_variables ? "two variables with the equality"
                                                       : "one variable after eliminating lambda1") +
                     (a->needs_local ? ", local optimizer by option local_algorithm" : "");
  return spec;
}

std::vector<MethodSpec> nlopt_methods() {
  std::vector<MethodSpec> methods;
  methods.push_back(make_method({"nlopt_slsqp", "NLopt LD_SLSQP, two variables with the equality",
                                 NloptForm::two_variables, false},
                                tol::method::nlopt_slsqp, exchange_with_tolerances(1e-10, 1e-9),
                                {{"algorithm", std::string("LD_SLSQP")},
                                 {"constraint_tol", 1e-14},
                                 {"ftol_rel", 1e-15},
                                 {"xtol_rel", 1e-14},
                                 {"maxeval", 1000LL},
                                 {"max_time_s", 10.0},
                                 {"box", 2.0}}));
  methods.push_back(make_method(
      {"nlopt_cobyla", "NLopt LN_COBYLA (derivative-free), one variable after eliminating lambda1",
       NloptForm::one_variable, false},
      tol::method::nlopt_cobyla, exchange_with_tolerances(1e-8, 1e-8),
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
                   NloptForm::one_variable, false},
                  tol::method::nlopt_mma, exchange_with_tolerances(1e-7, 1e-7),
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
       NloptForm::one_variable, false},
      tol::method::nlopt_auglag, exchange_with_tolerances(1e-8, 1e-8),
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
                   NloptForm::one_variable, true},
                  tol::method::nlopt_isres, exchange_with_tolerances(1e-6, 1e-2),
                  {{"algorithm", std::string("GN_ISRES")},
                   {"constraint_tol", 0.0},
                   {"ftol_rel", 1e-14},
                   {"xtol_rel", 1e-12},
                   {"maxeval", 4000LL},
                   {"max_time_s", 10.0},
                   {"box", 2.0},
                   {"seed", 20261214LL},
                   // Not NLopt's 20 (n + 1) = 40, and NLopt's above degree 36: why is at
                   // population_for_degree.
                   {"population", 25LL},
                   {"population_up_to_degree", 36LL}}));
  return methods;
}

}  // namespace arcverify::detail

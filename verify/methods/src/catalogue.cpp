#include "arcverify/methods/catalogue.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <utility>

#include "adapters.hpp"
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/paper_printed.hpp"
#include "interval_verdict.hpp"

namespace arcverify {
namespace {

// The certified method's options: the solver's (certified.hpp) and whether to prove.
struct CertifiedMethodOptions {
  double lower_step = default_certified_options().lower_step;  // [-], relative
  int max_rounds = default_certified_options().max_rounds;
  int samples = default_certified_options().samples;
  bool prove = true;  // the interval proved in ball arithmetic (docs/design.md §2.5)
};

// The ranges are the solver's own (validate_options, certified.hpp).
const std::vector<OptionField<CertifiedMethodOptions>>& certified_fields() {
  using C = CertifiedMethodOptions;
  static const std::vector<OptionField<C>> fields = [] {
    std::vector<OptionField<C>> f{
        number_option("lower_step", &C::lower_step, 0.0, tol::certified_interval_width / 4,
                      "each round's lower end lies this far below the upper bound (relative)"),
        number_option("max_rounds", &C::max_rounds, 1, limits::certified_max_rounds,
                      "cutting rounds before giving up (status failed)"),
        number_option("samples", &C::samples, 1, limits::certified_samples,
                      "uniform tau samples of the first upper bound (at least 2n are taken)"),
        number_option("prove", &C::prove, 0, 1,
                      "1: the interval proved in ball arithmetic (Arb); 0: left out")};
    f[0].row.min_open = true;
    return f;
  }();
  return fields;
}

// The reference's interval proved in ball arithmetic (docs/design.md §2.5) and said in the result
// (interval_verdict.hpp; where the proof fails the interval rests on the rounding model).
void attach_proof(const Problem& p, MethodResult& r) {
  if (r.status != Status::ok || !r.lambda2_interval) return;
  const IntervalProof proof = prove_interval(p, r.lambda2_interval->first,
                                             r.lambda2_interval->second, r.max_accel_at / p.tf);
  record_interval_verdict(proof, r);
}

// The run record of a two-term point: status ok, the point's numbers, its derived fields.
MethodResult from_point(const TwoTermPoint& point) {
  MethodResult r;
  r.status = Status::ok;
  r.lambda1 = point.lambda1;
  r.lambda2 = point.lambda2;
  set_derived(r, point.derived);
  r.s_max = point.s_max;
  r.active_bound = point.active_bound;
  return r;
}

MethodResult run_closed_form(const Problem& p) {
  TwoTermPoint point;
  try {
    point = closed_form(p);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  MethodResult r = from_point(point);
  r.message = "corrected eqs. (8a), (8b), (10); active: " + std::string(to_string(r.active_bound));
  return r;
}

MethodResult run_paper_printed(const Problem& p) {
  PrintedForm printed;
  try {
    printed = paper_printed(p);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);
  }
  MethodResult r = from_point(printed);
  r.message =
      "eqs. (8a)-(10) as printed: second bound sqrt(phi/c)(-1/(n-1))/tf^(n-3) is negative, so "
      "min() picks it";
  r.example_s_max = printed.example_s_max;
  return r;
}

// The bracket as the reference's run record: failed (with the reason) when no lower end was
// certified, the binding points in the message, then the proof when option prove is 1.
MethodResult run_certified(const Problem& p, const Options& given) {
  const CertifiedMethodOptions o = read_options(certified_fields(), given);
  CertifiedOptimum optimum;
  try {
    optimum = certified(p, {o.lower_step, o.max_rounds, o.samples});
  } catch (const InvalidInput& e) {
    return invalid_result("", e);
  }
  MethodResult r = from_point(optimum);
  r.status = optimum.failure ? Status::failed : Status::ok;
  r.message = optimum.failure ? *optimum.failure
                              : "theta2* in [lo, hi] after " + std::to_string(optimum.rounds) +
                                    " rounds; lo certified feasible, lambda2 = hi (the binding "
                                    "point's bound)";
  r.iterations = optimum.rounds;
  r.evaluations = optimum.evaluations;
  r.lambda2_interval = optimum.lambda2_interval;
  std::string where;
  for (double tau : optimum.binding_tau) {
    where += (where.empty() ? "" : ", ") + std::to_string(tau);
  }
  r.message += "; binding at tau = " + where;
  if (o.prove) attach_proof(p, r);
  return r;
}

std::vector<MethodSpec> closed_methods() {
  std::vector<MethodSpec> methods;
  methods.push_back({"closed_form",
                     "the paper's closed form, errata corrected (eqs. 8a, 8b, 10)",
                     MethodRole::subject,
                     tol::method::closed_form,
                     {},
                     [](const Problem& p, const Options&) { return run_closed_form(p); },
                     std::nullopt});
  methods.push_back({"paper_printed",
                     "eqs. (8a)-(10) exactly as printed",
                     MethodRole::printed,
                     std::nullopt,
                     {},
                     [](const Problem& p, const Options&) { return run_paper_printed(p); },
                     std::nullopt});
  methods.push_back({"certified", "certified optimum of the two-term problem, as an interval",
                     MethodRole::reference, tol::method::certified,
                     option_table(certified_fields(), CertifiedMethodOptions{}), run_certified,
                     std::nullopt});
  return methods;
}

std::deque<MethodSpec>& catalogue() {
  static std::deque<MethodSpec> methods = [] {
    const std::vector<MethodSpec> closed = closed_methods();
    std::deque<MethodSpec> all(closed.begin(), closed.end());
    all.push_back(detail::ipopt_method());
    for (auto& spec : detail::nlopt_methods()) all.push_back(std::move(spec));
    for (auto& spec : detail::best_possible_methods()) all.push_back(std::move(spec));
    return all;
  }();
  return methods;
}

}  // namespace

std::string_view to_string(MethodRole role) {
  switch (role) {
    case MethodRole::reference:
      return "reference";
    case MethodRole::subject:
      return "subject";
    case MethodRole::printed:
      return "printed";
    case MethodRole::optimizer:
      return "optimizer";
    case MethodRole::bound:
      return "bound";
  }
  return "optimizer";
}

const std::deque<MethodSpec>& all_methods() {
  return catalogue();
}

const MethodSpec* find_method(std::string_view name) {
  for (const auto& m : catalogue()) {
    if (m.name == name) return &m;
  }
  // nlopt:NAME methods exist once named (a grid, the command line, a manifest's results).
  if (detail::is_nlopt_algorithm_method(name)) {
    try {
      catalogue().push_back(detail::nlopt_algorithm_method(std::string(name)));
      return &catalogue().back();
    } catch (const InvalidInput&) {
      return nullptr;
    }
  }
  return nullptr;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& m : catalogue()) names.push_back(m.name);
  return names;
}

std::optional<MethodRole> role_of(std::string_view method) {
  const MethodSpec* spec = find_method(method);
  return spec ? std::optional<MethodRole>(spec->role) : std::nullopt;
}

bool has_role(std::string_view method, MethodRole role) {
  return role_of(method) == role;
}

const std::string& reference_method() {
  static const std::string name = [] {
    for (const auto& m : catalogue()) {
      if (m.role == MethodRole::reference) return m.name;
    }
    return std::string();
  }();
  return name;
}

void add_method(MethodSpec spec) {
  if (find_method(spec.name)) {
    throw std::logic_error("method '" + spec.name + "' is defined twice");
  }
  catalogue().push_back(std::move(spec));
}

void check_user_method_name(const std::string& name, std::string_view kind) {
  constexpr std::size_t max_length = 64;
  const bool allowed_chars = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-';
  });
  if (name.empty() || name.size() > max_length || !allowed_chars) {
    throw InvalidInput(std::string(kind) + " name '" + name.substr(0, 80) +
                       "': must be 1 to 64 letters, digits, '_', '.' or '-'");
  }
}

std::vector<std::string> nlopt_algorithm_methods() {
  return detail::nlopt_algorithm_method_names();
}

std::vector<std::string> parse_method_list(std::string_view list) {
  if (list == "all") return method_names();
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name(list.substr(start, end - start));
    if (!find_method(name) && detail::is_nlopt_algorithm_method(name)) {
      detail::nlopt_algorithm_method(name);  // throws the reason, with the list that fits
    }
    if (!find_method(name)) {
      std::string known;
      for (const auto& n : method_names()) known += (known.empty() ? "" : ", ") + n;
      throw InvalidInput("unknown method '" + name + "'; known: all, " + known);
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    start = end + 1;
  }
  return out;
}

MethodResult run_method(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides) {
  Options options = merged_options(spec, overrides);
  const auto start = std::chrono::steady_clock::now();
  MethodResult r;
  try {
    r = spec.run(problem, options);
  } catch (const std::exception& e) {
    r = MethodResult{};
    r.status = Status::failed;
    r.message = std::string("exception: ") + e.what();
  }
  r.method = spec.name;
  r.options = std::move(options);  // the run is done with them
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace arcverify

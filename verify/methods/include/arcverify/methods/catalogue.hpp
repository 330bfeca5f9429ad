#pragma once
// Every method arcverify runs, by name, with its role, its tolerance and its option table. Callers
// ask a method's role, never compare its name.
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/methods/best_possible.hpp"
#include "arcverify/methods/method_options.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/methods/option_table.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

enum class MethodRole {
  reference,  // the certified optimum every other result of its case is compared with
  subject,    // the closed form under test: exact against the reference
  printed,    // the formula as printed: expected to differ, judged by its errata
  optimizer,  // a numerical optimizer of the same problem: within its own tolerance
  bound,  // the answer to a wider problem (docs/design.md §2.9, §2.10): judged by the bound checks
};
std::string_view to_string(MethodRole role);

struct MethodSpec {
  std::string name;         // as on the command line and in every report
  std::string description;  // one line
  MethodRole role = MethodRole::optimizer;
  std::optional<MethodTolerance> tolerance;  // against the reference; none for `printed`
  // Every option the method takes: its default, its allowed range or values and its meaning.
  // Overrides are checked against it (check_options) before anything runs.
  OptionTable options;
  // Runs the method with a complete option set (defaults merged with overrides). Never throws
  // for a valid problem: failures are statuses.
  std::function<MethodResult(const Problem&, const Options&)> run;
  // Role bound only: what it answers (best_possible.hpp).
  std::optional<BoundKind> bound;
};

// In report order: closed forms, reference, optimizers, then methods added at start-up.
// A deque: a method added later (add_method, or find_method meeting an nlopt:NAME) leaves every
// reference and pointer to the others valid.
const std::deque<MethodSpec>& all_methods();
const MethodSpec* find_method(std::string_view name);
std::vector<std::string> method_names();

// The role of a method by name; nullopt for a name the catalogue does not hold (results written
// by another build).
std::optional<MethodRole> role_of(std::string_view method);
bool has_role(std::string_view method, MethodRole role);
// The name of the one reference method.
const std::string& reference_method();

// Adds a method before any run (a test's fault methods; external candidates). A name the
// catalogue holds already is a defect of the caller (std::logic_error): callers that take names
// from input check them first.
void add_method(MethodSpec spec);

// The rule for every name a user gives a method (a candidate, a named variant): 1 to 64 letters,
// digits, '_', '.' or '-'. Throws InvalidInput "KIND name '...': must be ...".
void check_user_method_name(const std::string& name, std::string_view kind);

// Besides the catalogue: "nlopt:NAME" for every NLopt algorithm of this build that can take the
// problem (a method once named: find_method adds it), formulation chosen from what it takes.
std::vector<std::string> nlopt_algorithm_methods();

// Parses "all" or a comma-separated list; throws InvalidInput naming an unknown method (or, for
// nlopt:NAME, why that algorithm cannot take the problem, with the list of those that can).
std::vector<std::string> parse_method_list(std::string_view list);

// Runs one method with the given overrides; times it; never throws for a valid problem.
MethodResult run_method(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides);

}  // namespace arcverify

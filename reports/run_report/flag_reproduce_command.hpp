#pragma once
// The one shell command that re-runs a flag's case and method and judges it (docs/design.md
// §4.6): `PROGRAM solve --n N --tf T --phi P --c C --method M [-o M.k=v ...]
// [--candidate NAME=CMD] [--tolerance M.k=v ...] [--registry FILE] --check`. Numbers print in
// their shortest round-trip form, every word is quoted for a POSIX shell, and the command runs
// as printed from any directory: PROGRAM is the binary that wrote it (shell_command.hpp), the
// registry's path is absolute, and so is every word of a candidate's command that names a file
// relative to the directory the report ran in.
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify::reports {

// What a run used beyond the case: its options, tolerances, variants, candidates (the recorded
// grid), the methods of role bound (judged against each other per case) and the registry.
struct ReproduceContext {
  OptionOverrides options;
  ToleranceOverrides tolerances;
  std::vector<VariantSpec> variants;
  std::vector<CandidateSpec> candidates;
  std::vector<std::string> bound_methods;
  std::string registry_path;  // absolute; empty: the default registry, so not on the command line
  std::string program = "arcverify";  // the command's first word, quoted (program_word)
};

// `registry_path` is made absolute, and so are the candidates' words that name files relative
// to the current directory.
ReproduceContext reproduce_context(const Grid& grid, const std::string& registry_path,
                                   const std::string& program = "arcverify");

// The methods `solve` runs for `method` (a bound method brings the run's other bound methods).
std::vector<std::string> methods_for(const std::string& method, const ReproduceContext& context);

// The command for (problem, method). A variant is run as its base method with the variant's
// options (solve knows no variants); a candidate's env and cwd are not carried.
std::string reproduce_command(const Problem& problem, const std::string& method,
                              const ReproduceContext& context);

// The command for a flag, or empty for a kind no single case can raise (consistency compares
// cases with equal (n, kappa)).
std::string reproduce_command(const Flag& flag, const ReproduceContext& context);

}  // namespace arcverify::reports

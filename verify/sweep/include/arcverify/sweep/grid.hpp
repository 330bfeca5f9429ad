#pragma once
// Grid files (TOML) and their deterministic expansion into cases (docs/design.md §4.1).
//
//   [grid]                      # each axis: a list, or { linspace = [start, stop, count] },
//   n = { range = [3, 12] }     # { logspace = [start, stop, count] } (values, geometric), and
//   tf = [0.5, 2, 8]            # for n also { range = [first, last] }
//   phi = [1.0]                 # give phi, or kappa (then phi = kappa c / tf^2), not both
//   c = [1.0]
//   switch_offsets = [-1e-6, 0, 1e-6]   # optional, with kappa: adds kappa_switch(n) (1 + d)
//   [run]
//   methods = ["closed_form", "certified"]   # or "all"
//   case_timeout_s = 60.0
//   [options.ipopt]             # per-method options, as --option ipopt.tol=1e-10
//   tol = 1e-10
//   [tolerances.ipopt]          # per-method tolerance overrides for the report
//   s_max_rel = 5e-2
//   [candidates.mine]           # an external candidate (grid_candidates.hpp): runs a command
//   command = ["python3", "impl.py"]
//   [variants.ipopt_adaptive]   # a method under another name and defaults (named_variant.hpp)
//   method = "ipopt"
//   options = { mu_strategy = "adaptive" }
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/methods/method_options.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/methods/named_variant.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

// Kept small (no strings): a grid's cases are held in memory for the whole sweep.
struct GridCase {
  Problem problem;
  std::string id() const { return case_id(problem); }  // stable: from the values
};

struct Grid {
  std::string source;  // the file, or "built-in default"
  std::string text;    // the TOML itself, kept in every manifest
  std::vector<GridCase> cases;
  std::vector<std::string> methods;
  OptionOverrides options;
  ToleranceOverrides tolerances;
  double case_timeout_s = 60.0;  // per case and method [s]
  // External candidates (in the catalogue once added), from the file and the command line;
  // each also in `methods`. Their hellos, once greeted, go into the manifest.
  std::vector<CandidateSpec> candidates;
  std::map<std::string, CandidateHello> hellos;
  std::vector<VariantSpec> variants;  // named variants of methods, in the catalogue once parsed
  std::string hash;  // of the expansion, methods, options, tolerances and candidates
};

// Throws InvalidInput naming the file, line and key.
Grid parse_grid(const std::string& text, const std::string& source);
Grid load_grid_file(const std::string& path);
Grid default_grid();
const std::string& default_grid_text();

// One FNV-1a (64-bit) step over `text` from the state `h`: the hash of a grid, and of the series
// its hunts are runs of (verify/hunt). refresh_hash starts from its own basis, recorded in every
// store and manifest since the first grid, so it stays.
std::uint64_t fnv1a(std::uint64_t h, std::string_view text);

// Replaces the grid's methods (from --methods) and recomputes the hash.
void set_methods(Grid& grid, const std::vector<std::string>& methods);
// Recomputes the hash after the grid's options or tolerances changed.
void refresh_hash(Grid& grid);
// Adds a candidate (to the catalogue, the grid and its methods) and recomputes the hash; throws
// InvalidInput for a name taken by a method or by another candidate.
void add_grid_candidate(Grid& grid, const CandidateSpec& spec);

}  // namespace arcverify

// The built-in default grid, which `arcverify run` uses with no --grid.
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

// n 3..12; kappa over both regimes (1e-2..1e6) and closely around each n's switch; three t_f
// and three c, so every (n, kappa) appears 9 times (the equal-kappa consistency check).
// 10 x (15 + 9) x 3 x 3 = 2160 cases. Every method but limit_transcription, the slowest by far
// (docs/performance.md): grids/best_possible.toml runs it.
const std::string& default_grid_text() {
  static const std::string text = R"(# arcverify built-in default grid
[grid]
n = { range = [3, 12] }
kappa = { logspace = [1e-2, 1e6, 15] }
switch_offsets = [-1e-2, -1e-4, -1e-6, -1e-9, 0.0, 1e-9, 1e-6, 1e-4, 1e-2]
tf = [0.5, 2.0, 8.0]
c = [0.5, 1.0, 4.0]

[run]
methods = ["closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp", "nlopt_cobyla",
           "nlopt_mma", "nlopt_auglag", "nlopt_isres", "physical_limit", "general_poly",
           "general_poly_slsqp"]
case_timeout_s = 60.0
)";
  return text;
}

Grid default_grid() {
  return parse_grid(default_grid_text(), "built-in default");
}

}  // namespace arcverify

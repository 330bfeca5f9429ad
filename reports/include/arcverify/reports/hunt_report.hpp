#pragma once
// A hunt's documents (docs/design.md §4.10): DIR/hunt.json (per method its evaluations, best
// badness and findings, each with the flag's `reproduce` command, the same one function a
// report's flags use, §4.6), and DIR/hunt.md and hunt.html (one document: the methods, the
// findings, and a plot per method of badness over (n, kappa), the findings marked).
#include <string>

#include "arcverify/hunt/hunt.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify::reports {

// `registry_path`: as the hunt judged with (empty: the default, not on the command line).
void write_hunt_report(const HuntResult& hunt, const Grid& grid, const std::string& registry_path,
                       const std::string& out_dir);

}  // namespace arcverify::reports

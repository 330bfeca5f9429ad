#pragma once
// A hunt's documents (docs/design.md §4.10): DIR/hunt.json (per method its evaluations, best
// badness and findings, each with the flag's `reproduce` command, the same one function a
// report's flags use, §4.6), and DIR/hunt.md and hunt.html (one document: the methods, the
// findings, and a plot per method of badness over (n, kappa), the findings marked).
#include <cstdint>
#include <string>
#include <vector>

#include "arcverify/hunt/hunt.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify::reports {

// DIR/hunt.json, typed, as the history store keeps it (design.md §4.10): its one reader, beside
// its one writer, so that the store's users (the record, the site) read no key of it.
struct HuntDocument {
  struct Case {
    int n = 3;
    double tf = 1, phi = 1, c = 1, kappa = 1;  // [s], [m/s^2], [m], [-]
  };
  struct Finding {
    std::string kind;
    bool known = false;  // the registry expects it
    Case found;
    double badness = 0;
    Case shrunk;
    double shrunk_badness = 0;
    std::string reproduce;  // the shrunk case's `solve --check` command
  };
  struct Method {
    std::string method;
    long long evaluations = 0;
    double best_badness = 0;
    Case best_case;
    std::vector<Finding> findings;
  };
  std::uint64_t seed = 1;
  long long evaluations = 0, evaluations_limit = 0;
  bool budget_cut = false;
  double wall_time_s = 0;  // [s]
  HuntBox box;
  std::vector<Method> methods;
};

// Throws InvalidInput naming `where` and the key for a document that is not one.
HuntDocument hunt_document_from_json(const Json& j, const std::string& where);

// `registry_path`: as the hunt judged with (empty: the default, not on the command line).
// Returns hunt.json's document (what the history store keeps of the hunt).
Json write_hunt_report(const HuntResult& hunt, const Grid& grid, const std::string& registry_path,
                       const std::string& out_dir);

}  // namespace arcverify::reports

#pragma once
// The hunt (docs/design.md §4.10): a seeded falsification search of a grid's box for each
// method's worst case, judged by the table of checks as a badness (badness.hpp). Three phases —
// the box's corners and edges, a space-filling sample, local refinement from the best points
// restarted while budget remains — then each finding shrunk to its simplest case. Every
// evaluation is streamed to DIR/evaluations.jsonl, so a killed hunt resumes with the same
// sequence: the strategy is deterministic given its seed and the evaluations it has seen.
#include <cstdint>
#include <string>
#include <vector>

#include "arcverify/compare/known_findings.hpp"
#include "arcverify/hunt/badness.hpp"
#include "arcverify/hunt/hunt_box.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

namespace hunt_limits {
inline constexpr long long evaluations_max = 10'000'000;
inline constexpr int shrink_evaluations = 48;  // re-judged cases per finding, at most
}  // namespace hunt_limits

struct HuntOptions {
  std::vector<std::string> methods;  // hunted (each with the reference on every case)
  long long evaluations = 400;       // cases judged by the three phases, at most
  double budget_s = 0.0;             // wall time of the phases, at most; 0: none [s]
  std::uint64_t seed = 1;
  int jobs = 1;  // worker processes for the phases' batches
  std::vector<KnownFinding> registry;
  std::string out_dir;
  bool resume = false;
  bool progress = true;
};

struct Evaluation {
  long long index = 0;
  std::string phase;  // corner, fill, refine, shrink
  HuntCase hunt_case;
  std::vector<MethodVerdict> verdicts;  // one per method evaluated on it
};

struct Finding {
  std::string method, kind;
  bool known = false;  // the registry expects the flag: known, not new
  HuntCase original;
  double badness = 0.0;
  HuntCase shrunk;  // the simplest case that still earns `kind` (original if none simpler)
  double shrunk_badness = 0.0;
};

struct MethodHunt {
  std::string method;
  long long evaluations = 0;  // cases judged for this method, shrinking included
  double best_badness = hunt_badness::floor_badness;
  HuntCase best_case;
  std::vector<Finding> findings;  // one per flag kind, its worst case
};

struct HuntResult {
  HuntBox box;
  std::uint64_t seed = 1;
  long long evaluations = 0;  // of the phases (shrinking not counted)
  long long evaluations_limit = 0;
  bool budget_cut = false;  // --budget-s ended the phases before --evaluations did
  double wall_time_s = 0.0;
  std::vector<MethodHunt> methods;
  std::vector<Evaluation> evaluated;  // every one, in order (the plots)
  long long new_findings() const;
};

// Runs the hunt into options.out_dir (which the caller has claimed: the --out policy). Throws
// InvalidInput for bad input (a resume of another hunt) and std::runtime_error for an internal
// failure.
HuntResult run_hunt(const Grid& grid, const HuntOptions& options);

}  // namespace arcverify

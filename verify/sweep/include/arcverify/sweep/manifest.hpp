#pragma once
// A sweep's side of DIR/manifest.json (the record itself: arcverify/results/manifest.hpp): the
// manifest of a new run, the check that a resume continues the same run, and the grid a
// manifest records, expanded again.
#include "arcverify/results/manifest.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/sweep.hpp"

namespace arcverify {

// The time now, UTC, as the manifests write it (2026-12-15T01:02:03Z).
std::string utc_now();

// Versions of everything that computes: arcverify and its revision, the optimizers (asked of
// methods/), the libraries, the compiler; in the manifest's order.
using ToolVersions = std::vector<std::pair<std::string, std::string>>;
ToolVersions tool_versions();

// The manifest of a sweep that starts now: end null, complete false.
Manifest new_manifest(const Grid& grid, const SweepOptions& options);

// The grid a manifest records (its text, methods, option overrides and candidates), expanded
// again: the one expansion of a recorded grid, made once by each command that needs it (report,
// merge). Like parsing any grid that declares candidates, it adds them to the catalogue. Throws
// InvalidInput naming `where` when they no longer expand to the recorded hash.
Grid recorded_grid(const Manifest& manifest, const std::string& where);

// Adds the candidates the run declares to the method catalogue (the same spec again is a
// no-op): for a command that reads the run's results, whose methods they are. Reading a
// manifest never does this. Throws InvalidInput naming `where` for a record that is not a
// candidate's, or a name the catalogue holds for something else.
void register_run_candidates(const Manifest& manifest, const std::string& where);

// Throws InvalidInput unless `manifest` holds this grid and shard (a resume may not mix runs).
void check_resumable(const Manifest& manifest, const Grid& grid, const SweepOptions& options);

}  // namespace arcverify

#pragma once
// DIR/manifest.json of a sweep: what ran, with what, where and when (DESIGN §3).
#include "arcverify/results/result_json.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/sweep.hpp"

namespace arcverify {

// The time now, UTC, as the manifests write it (2026-12-15T01:02:03Z).
std::string utc_now();

// Versions of everything that computes: arcverify and its revision, the optimizers (asked of
// methods/), the libraries, the compiler.
Json tool_versions();

// The manifest of a sweep that starts now: end null, complete false.
Json new_manifest(const Grid& grid, const SweepOptions& options);

// DIR/manifest.json, checked for the shape every reader relies on (keys and their types, the
// shard k/n with 1 <= k <= n): throws InvalidInput naming the file and the first key that is
// missing or of another type. A manifest is input: it may be edited, truncated or from elsewhere.
Json read_manifest(const std::string& path);

// The grid a manifest records (its text, methods and option overrides), expanded again; throws
// InvalidInput naming `where` when they no longer expand to the recorded hash.
Grid recorded_grid(const Json& manifest, const std::string& where);

// Throws InvalidInput unless `manifest` holds this grid and shard (a resume may not mix runs).
void check_resumable(const Json& manifest, const Grid& grid, const SweepOptions& options);

}  // namespace arcverify

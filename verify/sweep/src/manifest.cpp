#include "arcverify/sweep/manifest.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <toml++/toml.h>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <ctime>

#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/library_versions.hpp"
#include "arcverify/methods/typed_override.hpp"
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/results/git_revision.hpp"
#include "arcverify/sweep/grid_candidates.hpp"

namespace arcverify {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

namespace {

std::string host_name() {
  char buffer[256] = {};
  gethostname(buffer, sizeof buffer - 1);
  return buffer;
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

RecordedOptions method_options(const Grid& grid) {
  RecordedOptions all;
  for (const auto& m : grid.methods)
    all.emplace_back(m, merged_options(*find_method(m), grid.options));
  return all;
}

}  // namespace

ToolVersions tool_versions() {
  ToolVersions v{{"arcverify", ARCVERIFY_VERSION_STRING}, {"git_revision", git_revision()}};
  for (const auto& [library, version] : optimizer_library_versions())
    v.emplace_back(library, version);
  v.emplace_back("arb", arb_version_string());
  v.emplace_back("eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                                      EIGEN_MINOR_VERSION));
  v.emplace_back("boost", fmt::format("{}.{}.{}", BOOST_VERSION / 100000,
                                      BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100));
  v.emplace_back("tomlplusplus",
                 fmt::format("{}.{}.{}", TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH));
  v.emplace_back("nlohmann_json",
                 fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                             NLOHMANN_JSON_VERSION_PATCH));
  v.emplace_back("compiler", compiler());
  return v;
}

namespace {

std::vector<Manifest::RecordedCandidate> candidate_records(const Grid& grid) {
  std::vector<Manifest::RecordedCandidate> out;
  for (const auto& c : grid.candidates) {
    const auto hello = grid.hellos.find(c.name);
    out.push_back(
        candidate_record(c, hello == grid.hellos.end() ? CandidateHello{} : hello->second));
  }
  return out;
}

}  // namespace

Manifest new_manifest(const Grid& grid, const SweepOptions& options) {
  Manifest m;
  m.versions = tool_versions();
  m.command = options.command;
  m.grid = {grid.source, grid.hash, static_cast<long long>(grid.cases.size()), grid.text};
  m.methods = grid.methods;
  m.options = method_options(grid);
  // Only what --option or [options] changed, as given: the grid's hash covers exactly these.
  m.overrides.assign(grid.options.begin(), grid.options.end());
  m.case_timeout_s = grid.case_timeout_s;
  m.shard = {options.shard.k, options.shard.n};
  m.jobs = options.jobs;
  m.host = host_name();
  m.start = utc_now();
  m.candidates = candidate_records(grid);
  return m;
}

Grid recorded_grid(const Manifest& manifest, const std::string& where) {
  Grid grid = parse_grid(manifest.grid.text, manifest.grid.source);
  // Typed, as recorded: no round-trip through "method.key=value" text.
  for (const auto& [method, options] : manifest.overrides) {
    for (const auto& [key, value] : options) add_override(grid.options, method, key, value);
  }
  // Candidates from the command line are not in the grid text: the manifest has them all.
  for (const auto& c : manifest.candidates) {
    const CandidateSpec spec = candidate_from_record(c, where);
    const bool in_text = std::any_of(grid.candidates.begin(), grid.candidates.end(),
                                     [&](const CandidateSpec& g) { return g.name == spec.name; });
    if (!in_text) add_grid_candidate(grid, spec);
    if (c.hello) grid.hellos[spec.name] = {c.hello->name, c.hello->version};
  }
  set_methods(grid, manifest.methods);
  if (grid.hash != manifest.grid.hash) {
    throw InvalidInput(fmt::format("{}: the grid text expands to {}, not the recorded {}", where,
                                   grid.hash, manifest.grid.hash));
  }
  return grid;
}

void register_run_candidates(const Manifest& manifest, const std::string& where) {
  for (const auto& c : manifest.candidates) add_candidate(candidate_from_record(c, where));
}

void check_resumable(const Manifest& manifest, const Grid& grid, const SweepOptions& options) {
  if (manifest.grid.hash != grid.hash) {
    throw InvalidInput("refusing to resume " + options.out_dir + ": it holds grid " +
                       manifest.grid.source + " (" + manifest.grid.hash + "), this is grid " +
                       grid.source + " (" + grid.hash +
                       "); without --grid, --resume takes the "
                       "recorded one");
  }
  if (manifest.shard.k != options.shard.k || manifest.shard.n != options.shard.n) {
    throw InvalidInput("refusing to resume " + options.out_dir + ": it holds shard " +
                       std::to_string(manifest.shard.k) + "/" + std::to_string(manifest.shard.n));
  }
}

}  // namespace arcverify

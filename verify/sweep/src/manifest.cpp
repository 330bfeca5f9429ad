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
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/results/atomic_file.hpp"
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

Json method_options(const Grid& grid) {
  Json all = Json::object();
  for (const auto& m : grid.methods) {
    all[m] = options_to_json(merged_options(*find_method(m), grid.options));
  }
  return all;
}

// Only what --option or [options] changed, as given: the grid's hash covers exactly these.
Json overrides_json(const OptionOverrides& overrides) {
  Json all = Json::object();
  for (const auto& [method, list] : overrides) all[method] = options_to_json(list);
  return all;
}

using Kind = Json::value_t;
bool is_kind(const Json& j, Kind kind) {
  if (kind == Kind::number_integer) return j.is_number_integer();
  if (kind == Kind::number_float) return j.is_number();
  return j.type() == kind;
}

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::object:
      return "an object";
    case Kind::array:
      return "an array";
    case Kind::string:
      return "a string";
    case Kind::boolean:
      return "true or false";
    case Kind::number_integer:
      return "an integer";
    default:
      return "a number";
  }
}

void require_key(const Json& j, const std::string& path, const std::string& key, Kind kind,
                 const std::string& where = "") {
  const auto it = j.find(key);
  if (it == j.end() || !is_kind(*it, kind)) {
    throw InvalidInput(fmt::format("{}: key '{}{}' {}: must be {}", path, where, key,
                                   it == j.end() ? "missing" : "of another type", kind_name(kind)));
  }
}

void check_manifest_shape(const Json& m, const std::string& path) {
  if (!m.is_object()) throw InvalidInput(path + ": must be a JSON object (a sweep's manifest)");
  require_key(m, path, "grid", Kind::object);
  for (const char* key : {"source", "hash", "text"}) {
    require_key(m["grid"], path, key, Kind::string, "grid.");
  }
  require_key(m, path, "methods", Kind::array);
  for (const auto& method : m["methods"]) {
    if (!method.is_string()) throw InvalidInput(path + ": key 'methods' must hold strings");
  }
  require_key(m, path, "shard", Kind::object);
  require_key(m["shard"], path, "k", Kind::number_integer, "shard.");
  require_key(m["shard"], path, "n", Kind::number_integer, "shard.");
  const long long k = m["shard"]["k"], n = m["shard"]["n"];
  if (!(n >= 1 && n <= limits::shards_max && k >= 1 && k <= n)) {
    throw InvalidInput(fmt::format("{}: shard {}/{}: must be K/N with 1 <= K <= N <= {}", path, k,
                                   n, limits::shards_max));
  }
  require_key(m, path, "versions", Kind::object);
  for (const char* key : {"start", "host"}) require_key(m, path, key, Kind::string);
  require_key(m, path, "jobs", Kind::number_integer);
  if (m.contains("overrides")) {
    require_key(m, path, "overrides", Kind::object);
    for (const auto& [method, options] : m["overrides"].items()) {
      require_key(m["overrides"], path, method, Kind::object, "overrides.");
    }
  }
  if (m.contains("resumed")) require_key(m, path, "resumed", Kind::array);
  if (!m.contains("end") || !(m["end"].is_null() || m["end"].is_string())) {
    throw InvalidInput(path + ": key 'end' missing or of another type: must be null or a string");
  }
}

}  // namespace

Json read_manifest(const std::string& path) {
  Json m = read_json_file(path);
  check_manifest_shape(m, path);
  // Its candidates are methods of its results: known to whoever reads them.
  if (const auto it = m.find("candidates"); it != m.end()) {
    if (!it->is_array()) throw InvalidInput(path + ": candidates: must be an array");
    for (const auto& c : *it) add_candidate(candidate_from_json(c, path));
  }
  return m;
}

Json tool_versions() {
  Json v{{"arcverify", ARCVERIFY_VERSION_STRING}, {"git_revision", git_revision()}};
  for (const auto& [library, version] : optimizer_library_versions()) v[library] = version;
  v["arb"] = arb_version_string();
  v["eigen"] =
      fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  v["boost"] = fmt::format("{}.{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000,
                           BOOST_VERSION % 100);
  v["tomlplusplus"] = fmt::format("{}.{}.{}", TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH);
  v["nlohmann_json"] = fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                   NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
  v["compiler"] = compiler();
  return v;
}

namespace {

Json candidates_json(const Grid& grid) {
  Json out = Json::array();
  for (const auto& c : grid.candidates) {
    const auto hello = grid.hellos.find(c.name);
    out.push_back(candidate_json(c, hello == grid.hellos.end() ? CandidateHello{} : hello->second));
  }
  return out;
}

}  // namespace

Json new_manifest(const Grid& grid, const SweepOptions& options) {
  return Json{{"tool", "arcverify"},
              {"versions", tool_versions()},
              {"command", options.command},
              {"grid",
               {{"source", grid.source},
                {"hash", grid.hash},
                {"cases", grid.cases.size()},
                {"text", grid.text}}},
              {"methods", grid.methods},
              {"options", method_options(grid)},
              {"overrides", overrides_json(grid.options)},
              {"case_timeout_s", grid.case_timeout_s},
              {"shard", {{"k", options.shard.k}, {"n", options.shard.n}}},
              {"jobs", options.jobs},
              {"host", host_name()},
              {"start", utc_now()},
              {"end", nullptr},
              {"complete", false},
              {"resumed", Json::array()},
              {"candidates", candidates_json(grid)}};
}

Grid recorded_grid(const Json& manifest, const std::string& where) {
  Grid grid = parse_grid(manifest.at("grid").at("text").get<std::string>(),
                         manifest.at("grid").at("source").get<std::string>());
  if (const auto it = manifest.find("overrides"); it != manifest.end()) {
    for (const auto& [method, options] : it->items()) {
      for (const auto& [key, value] : options.items()) {
        const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
        add_override(grid.options, method + "." + key + "=" + text);
      }
    }
  }
  // Candidates from the command line are not in the grid text: the manifest has them all.
  for (const auto& c : manifest.value("candidates", Json::array())) {
    const CandidateSpec spec = candidate_from_json(c, where);
    const bool in_text = std::any_of(grid.candidates.begin(), grid.candidates.end(),
                                     [&](const CandidateSpec& g) { return g.name == spec.name; });
    if (!in_text) add_grid_candidate(grid, spec);
    if (c.contains("hello") && c["hello"].is_object()) {
      grid.hellos[spec.name] = {c["hello"].value("name", ""), c["hello"].value("version", "")};
    }
  }
  set_methods(grid, manifest.at("methods").get<std::vector<std::string>>());
  const std::string recorded = manifest.at("grid").at("hash").get<std::string>();
  if (grid.hash != recorded) {
    throw InvalidInput(fmt::format("{}: the grid text expands to {}, not the recorded {}", where,
                                   grid.hash, recorded));
  }
  return grid;
}

void check_resumable(const Json& manifest, const Grid& grid, const SweepOptions& options) {
  const std::string previous = manifest.at("grid").at("hash").get<std::string>();
  if (previous != grid.hash) {
    throw InvalidInput("refusing to resume " + options.out_dir + ": it holds grid " + previous +
                       ", this is grid " + grid.hash);
  }
  const Json& shard = manifest.at("shard");
  if (shard.at("k").get<int>() != options.shard.k || shard.at("n").get<int>() != options.shard.n) {
    throw InvalidInput("refusing to resume " + options.out_dir + ": it holds shard " +
                       std::to_string(shard.at("k").get<int>()) + "/" +
                       std::to_string(shard.at("n").get<int>()));
  }
}

}  // namespace arcverify

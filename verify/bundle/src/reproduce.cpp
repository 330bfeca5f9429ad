#include "arcverify/bundle/reproduce.hpp"

#include <fmt/format.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>

#include "arcverify/bundle/archive.hpp"
#include "arcverify/bundle/sha256sums.hpp"
#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "result_index.hpp"
#include "result_match.hpp"

namespace arcverify::bundle {
namespace {

namespace fs = std::filesystem;

// DIR.partial-XXXXXX beside DIR: the bundle is extracted and checked there, and only renamed to
// DIR once it passes, so that a refused bundle leaves nothing.
class Partial {
 public:
  explicit Partial(const std::string& out_dir) {
    std::string pattern = fs::path(out_dir).lexically_normal().string();
    if (!pattern.empty() && pattern.back() == '/') pattern.pop_back();
    pattern += ".partial-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      throw InvalidInput("--out " + out_dir + ": cannot make a directory beside it");
    }
    path_ = pattern;
  }
  ~Partial() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  Partial(const Partial&) = delete;
  Partial& operator=(const Partial&) = delete;
  const std::string& path() const { return path_; }
  void commit(const std::string& to) {
    fs::rename(path_, to);
    path_.clear();
  }

 private:
  std::string path_;
};

void check_options(const ReproduceOptions& o) {
  if (!fs::is_regular_file(o.archive)) {
    throw InvalidInput(o.archive + ": no such file (give a bundle made by `arcverify bundle`)");
  }
  if (o.out_dir.empty()) throw InvalidInput("--out DIR is needed");
  if (fs::exists(o.out_dir))
    throw InvalidInput("--out " + o.out_dir + ": exists; give a new directory");
  const fs::path parent = fs::absolute(o.out_dir).parent_path();
  if (!fs::is_directory(parent)) {
    throw InvalidInput("--out " + o.out_dir + ": its directory " + parent.string() +
                       " does not exist");
  }
}

// The recorded grid, less the candidates that cannot start or greet here (each named in
// `unavailable`, its results then missing).
Grid grid_here(const Grid& recorded, std::vector<std::string>& unavailable) {
  Grid grid = recorded;
  std::vector<std::string> methods;
  for (const auto& m : grid.methods) {
    const CandidateSpec* spec = find_candidate(m);
    if (spec != nullptr) {
      try {
        grid.hellos[m] = greet_candidate(*spec);
      } catch (const InvalidInput& e) {
        unavailable.push_back(fmt::format("{}: {}", m, e.what()));
        continue;
      }
    }
    methods.push_back(m);
  }
  if (methods.size() != grid.methods.size()) set_methods(grid, methods);
  return grid;
}

Shard shard_of(const Manifest& manifest, const ReproduceOptions& o, const std::string& where) {
  const Shard recorded{manifest.shard.k, manifest.shard.n};
  if (!o.shard_given) return recorded;
  if (recorded.n != 1) {
    throw InvalidInput(
        fmt::format("--shard {}/{}: {} holds shard {}/{} of its grid; --shard "
                    "parts a whole run only (reproduce this one whole)",
                    o.shard.k, o.shard.n, where, recorded.k, recorded.n));
  }
  return o.shard;
}

// Keeps a difference when its kind still has room in the listing; counts it otherwise.
void keep(Reproduction& r, std::vector<ResultDifference>& listed, ResultDifference&& d) {
  if (listed.size() < limits::reproduce_listed_max) {
    listed.push_back(std::move(d));
  } else {
    ++r.unlisted;
  }
}

struct Listing {
  std::vector<ResultDifference> differ, missing, within;
};

ResultDifference missing_difference(const std::string& case_id, const std::string& method,
                                    bool recorded, const std::string& why) {
  ResultDifference d{case_id, method, Agreement::missing, "", {}};
  d.fields.push_back({"result", recorded ? "present" : "none", recorded ? why : "present",
                      "counted missing, apart from the differences", false});
  return d;
}

// One pair of the index, judged.
void compare_pair(Reproduction& r, Listing& listing, const Grid& grid, std::size_t t,
                  const detail::ResultIndex& index, std::uint64_t at_recorded, std::uint64_t at_now,
                  detail::LineReader& recorded, detail::LineReader& now) {
  const std::string id = grid.cases[index.case_of(t)].id();
  const std::string& method = grid.methods[index.method_of(t)];
  ResultDifference d;
  if (at_recorded == detail::no_line || at_now == detail::no_line) {
    const bool unavailable =
        std::any_of(r.unavailable.begin(), r.unavailable.end(),
                    [&](const std::string& u) { return u.rfind(method + ":", 0) == 0; });
    d = missing_difference(id, method, at_recorded != detail::no_line,
                           unavailable ? "none: the candidate cannot run here" : "none");
  } else {
    const Json a = Json::parse(recorded.at(at_recorded));
    const Json b = Json::parse(now.at(at_now));
    if (a.value("case_id", "") != id || b.value("case_id", "") != id ||
        a.value("method", "") != method || b.value("method", "") != method) {
      throw std::runtime_error(
          fmt::format("reproduce: the index of case {} method {} found "
                      "another line (a key collision)",
                      id, method));
    }
    d = detail::match_results(a, b, effective_tolerance(method, grid.tolerances));
  }
  r.counts.add(d.agreement);
  r.per_method[method].add(d.agreement);
  switch (d.agreement) {
    case Agreement::identical:
      break;
    case Agreement::within_tolerance:
      keep(r, listing.within, std::move(d));
      break;
    case Agreement::differ:
      keep(r, listing.differ, std::move(d));
      break;
    case Agreement::missing:
      keep(r, listing.missing, std::move(d));
      break;
  }
}

void compare_results(Reproduction& r, const Grid& grid, const std::string& recorded_path,
                     const std::string& now_path) {
  const detail::ResultIndex index(grid, r.shard);
  const std::vector<std::uint64_t> at_recorded = index.locate(recorded_path);
  const std::vector<std::uint64_t> at_now = index.locate(now_path);
  detail::LineReader recorded(recorded_path), now(now_path);
  Listing listing;
  for (std::size_t t = 0; t < index.size(); ++t) {
    compare_pair(r, listing, grid, t, index, at_recorded[t], at_now[t], recorded, now);
  }
  for (auto* list : {&listing.differ, &listing.missing, &listing.within}) {
    for (auto& d : *list) r.differences.push_back(std::move(d));
  }
}

// Extracts and checks the bundle in `partial`; returns the directory of its files.
std::string checked_bundle(const ReproduceOptions& o, const Partial& partial) {
  const std::string recorded = partial.path() + "/recorded";
  fs::create_directory(recorded);
  const std::string top = extract_tar_gz(o.archive, recorded);
  const std::string dir = recorded + "/" + top;
  try {
    check_sha256sums(dir);
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}; nothing run", o.archive, e.what()));
  }
  if (!fs::is_regular_file(dir + "/manifest.json")) {
    throw InvalidInput(o.archive +
                       ": holds no manifest.json: a paper bundle is reproduced by "
                       "`arcverify paper` (its README.md), not by reproduce");
  }
  return "recorded/" + top;
}

}  // namespace

const char* to_string(Agreement agreement) {
  switch (agreement) {
    case Agreement::identical:
      return "identical";
    case Agreement::within_tolerance:
      return "within_tolerance";
    case Agreement::differ:
      return "differ";
    case Agreement::missing:
      return "missing";
  }
  return "differ";
}

void AgreementCounts::add(Agreement a) {
  switch (a) {
    case Agreement::identical:
      ++identical;
      break;
    case Agreement::within_tolerance:
      ++within_tolerance;
      break;
    case Agreement::differ:
      ++differ;
      break;
    case Agreement::missing:
      ++missing;
      break;
  }
}

Reproduction reproduce_bundle(const ReproduceOptions& o) {
  check_options(o);
  Partial partial(o.out_dir);
  const std::string relative = checked_bundle(o, partial);
  const std::string where = o.archive + ": " + relative.substr(9) + "/manifest.json";
  const Manifest manifest = read_manifest(partial.path() + "/" + relative + "/manifest.json");
  register_run_candidates(manifest, where);  // the run's candidates are re-run here
  const Grid recorded = recorded_grid(manifest, where);
  Reproduction r;
  r.archive = o.archive;
  r.out_dir = o.out_dir;
  r.recorded_dir = o.out_dir + "/" + relative;
  r.shard = shard_of(manifest, o, where);
  r.grid_source = recorded.source;
  r.grid_hash = recorded.hash;
  r.recorded_host = manifest.host;
  r.recorded_end = manifest.end.value_or("");
  r.methods = recorded.methods;
  const Grid here = grid_here(recorded, r.unavailable);
  const Json environment = read_json_file(partial.path() + "/" + relative + "/environment.json");
  r.environment_here = environment_json(tool_versions());
  r.environment_differences = environment_differences(environment, r.environment_here);
  partial.commit(o.out_dir);

  SweepOptions s;
  s.out_dir = o.out_dir;
  s.jobs = o.jobs;
  s.shard = r.shard;
  s.progress = o.progress;
  s.command = o.command;
  run_sweep(here, s);
  compare_results(r, recorded, r.recorded_dir + "/results.jsonl", o.out_dir + "/results.jsonl");
  write_json_atomically(o.out_dir + "/environment.json", r.environment_here);
  return r;
}

}  // namespace arcverify::bundle

#include "arcverify/bundle/reproduce.hpp"

#include <fmt/format.h>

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
#include "compare_results.hpp"
#include "result_match.hpp"
#include "scratch_directory.hpp"

namespace arcverify::bundle {
namespace {

namespace fs = std::filesystem;

// DIR.partial-XXXXXX beside DIR: the bundle is extracted and checked there, and only renamed to
// DIR once it passes (keep_as), so that a refused bundle leaves nothing.
ScratchDirectory partial_beside(const std::string& out_dir) {
  std::string prefix = fs::path(out_dir).lexically_normal().string();
  if (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  auto partial = ScratchDirectory::beside(prefix + ".partial");
  if (!partial) throw InvalidInput("--out " + out_dir + ": cannot make a directory beside it");
  return std::move(*partial);
}

void check_options(const ReproduceOptions& o) {
  if (!fs::is_regular_file(o.archive)) {
    throw InvalidInput(o.archive + ": no such file (give a bundle made by `arcverify bundle`)");
  }
  if (o.out_dir.empty()) throw InvalidInput("--out DIR is needed");
  if (fs::exists(o.out_dir) && !o.resume) {
    throw InvalidInput("--out " + o.out_dir +
                       ": exists; give a new directory, or --resume to complete it");
  }
  if (o.resume && fs::exists(o.out_dir) && !fs::is_directory(o.out_dir))
    throw InvalidInput("--out " + o.out_dir + ": not a directory; cannot resume");
  const fs::path parent = fs::absolute(o.out_dir).parent_path();
  if (!fs::is_directory(parent)) {
    throw InvalidInput("--out " + o.out_dir + ": its directory " + parent.string() +
                       " does not exist");
  }
}

// The recorded methods that can run here: the candidates that cannot start or greet here are
// named in `unavailable` (their results then missing); the others' hellos go into the grid.
std::vector<std::string> methods_here(Grid& grid, std::vector<std::string>& unavailable) {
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
  return methods;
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

// One pair judged: its line in each file, or null where the file has none.
void compare_pair(Reproduction& r, Listing& listing, const Grid& grid,
                  const detail::PairPositions& positions, std::uint64_t t,
                  const std::string* recorded, const std::string* now) {
  const std::string id = grid.cases[positions.case_of(t)].id();
  const std::string& method = grid.methods[positions.method_of(t)];
  ResultDifference d;
  if (recorded == nullptr || now == nullptr) {
    const bool unavailable =
        std::any_of(r.unavailable.begin(), r.unavailable.end(),
                    [&](const std::string& u) { return u.rfind(method + ":", 0) == 0; });
    d = missing_difference(id, method, recorded != nullptr,
                           unavailable ? "none: the candidate cannot run here" : "none");
  } else {
    d = detail::match_results(Json::parse(*recorded), Json::parse(*now),
                              effective_tolerance(method, grid.tolerances));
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

}  // namespace

namespace detail {

// Both files read in the shard's pair order (ordered_results.hpp) and walked side by side.
void compare_results(Reproduction& r, const Grid& grid, const std::string& recorded_path,
                     const std::string& now_path, const std::string& out_dir,
                     std::size_t run_bytes) {
  const PairPositions positions(grid, r.shard);
  // DIR/.reproduce-sort: the sorted runs of both files, made afresh (a stale one from a killed
  // reproduce is removed) and removed however the comparison ends, after the runs' readers.
  const ScratchDirectory sort = ScratchDirectory::fresh(out_dir + "/.reproduce-sort");
  fs::create_directories(sort.path() + "/recorded");
  fs::create_directories(sort.path() + "/now");
  OrderedResults recorded(recorded_path, positions, sort.path() + "/recorded", run_bytes);
  OrderedResults now(now_path, positions, sort.path() + "/now", run_bytes);
  Listing listing;
  OrderedLine a, b;
  bool more_a = recorded.next(a), more_b = now.next(b);
  for (std::uint64_t t = 0; t < positions.size(); ++t) {
    const bool at_a = more_a && a.position == t, at_b = more_b && b.position == t;
    compare_pair(r, listing, grid, positions, t, at_a ? &a.text : nullptr,
                 at_b ? &b.text : nullptr);
    if (at_a) more_a = recorded.next(a);
    if (at_b) more_b = now.next(b);
  }
  for (auto* list : {&listing.differ, &listing.missing, &listing.within}) {
    for (auto& d : *list) r.differences.push_back(std::move(d));
  }
}

}  // namespace detail

namespace {

// Extracts and checks the bundle in `partial`; returns the directory of its files.
std::string checked_bundle(const ReproduceOptions& o, const ScratchDirectory& partial) {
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

namespace {

// The bundle checked in `partial` becomes DIR; with --resume of an existing DIR, the bundle's
// files there must be this bundle's, intact (the sweep's resume then checks the grid and shard).
void adopt(const ReproduceOptions& o, ScratchDirectory& partial, const std::string& relative) {
  if (!(o.resume && fs::exists(o.out_dir))) {
    partial.keep_as(o.out_dir);
    return;
  }
  const std::string there = o.out_dir + "/" + relative;
  if (!fs::is_regular_file(there + "/SHA256SUMS") ||
      sha256_of_file(there + "/SHA256SUMS") !=
          sha256_of_file(partial.path() + "/" + relative + "/SHA256SUMS")) {
    throw InvalidInput("--resume: " + o.out_dir + " holds no reproduction of " + o.archive +
                       " (its " + relative + "/SHA256SUMS differs or is missing)");
  }
  try {
    check_sha256sums(there);
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("--resume: {}: {}; nothing run", there, e.what()));
  }
}

Reproduction start_reproduction(const ReproduceOptions& o, const Manifest& manifest,
                                const Grid& recorded, const std::string& relative,
                                const std::string& where) {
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
  return r;
}

}  // namespace

Reproduction reproduce_bundle(const ReproduceOptions& o) {
  check_options(o);
  ScratchDirectory partial = partial_beside(o.out_dir);
  const std::string relative = checked_bundle(o, partial);
  const std::string where = o.archive + ": " + relative.substr(9) + "/manifest.json";
  const Manifest manifest = read_manifest(partial.path() + "/" + relative + "/manifest.json");
  register_run_candidates(manifest, where);  // the run's candidates are re-run here
  Grid grid = recorded_grid(manifest, where);
  Reproduction r = start_reproduction(o, manifest, grid, relative, where);
  const std::vector<std::string> here = methods_here(grid, r.unavailable);
  const Json environment = read_json_file(partial.path() + "/" + relative + "/environment.json");
  r.environment_here = environment_json(tool_versions());
  r.environment_differences = environment_differences(environment, r.environment_here);
  adopt(o, partial, relative);

  SweepOptions s;
  s.out_dir = o.out_dir;
  s.jobs = o.jobs;
  s.shard = r.shard;
  s.resume = o.resume;
  s.progress = o.progress;
  s.command = o.command;
  // One grid in memory: swept with the methods that run here, compared with every recorded one.
  if (here.size() != r.methods.size()) set_methods(grid, here);
  run_sweep(grid, s);
  if (here.size() != r.methods.size()) set_methods(grid, r.methods);
  detail::compare_results(r, grid, r.recorded_dir + "/results.jsonl", o.out_dir + "/results.jsonl",
                          o.out_dir);
  write_json_atomically(o.out_dir + "/environment.json", r.environment_here);
  return r;
}

}  // namespace arcverify::bundle

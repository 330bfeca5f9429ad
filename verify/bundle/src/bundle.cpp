#include "arcverify/bundle/bundle.hpp"

#include <fmt/format.h>

#include <ctime>
#include <filesystem>

#include "arcverify/bundle/archive.hpp"
#include "arcverify/bundle/environment.hpp"
#include "arcverify/bundle/sha256sums.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/run_outputs.hpp"
#include "arcverify/results/summary.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "scratch_directory.hpp"

namespace arcverify::bundle {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A directory beside OUT for the files the bundle makes itself, removed however it ends.
ScratchDirectory staging_beside(const std::string& out) {
  auto staging = ScratchDirectory::beside(out + ".staging");
  if (!staging) throw std::runtime_error("cannot make a directory beside " + out);
  return std::move(*staging);
}

// The manifest's UTC time ("2026-12-15T01:02:03Z") in seconds: every member is stamped with
// the run's end, so that one run bundles to the same bytes.
long long epoch_of(const std::string& utc) {
  std::tm tm{};
  if (strptime(utc.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm) == nullptr) return 0;
  return static_cast<long long>(timegm(&tm));
}

// Refuses a run that is not finished and reported; returns its manifest.
Manifest check_run(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) {
    throw InvalidInput(run_dir + ": not a directory (give a run's --out directory)");
  }
  const Manifest manifest = read_manifest(run_dir + "/manifest.json");
  if (!manifest.complete || !manifest.results ||
      manifest.results->lines != manifest.results->expected) {
    throw InvalidInput(run_dir +
                       ": the run is incomplete (--resume completes it); only a "
                       "finished run can be bundled");
  }
  for (const RunOutputSpec& o : run_output_table()) {
    if (o.bundle == InBundle::required &&
        !fs::is_regular_file(run_dir + "/" + std::string(o.name))) {
      throw InvalidInput(
          fmt::format("{}: no {} (run `arcverify report {}` first)", run_dir, o.name, run_dir));
    }
  }
  const Summary summary = read_summary(run_dir + "/summary.json");
  if (summary.verdict.rfind("INCOMPLETE", 0) == 0) {
    throw InvalidInput(run_dir +
                       ": its report says INCOMPLETE; only a finished run can be bundled");
  }
  if (summary.manifest.start != manifest.start ||
      summary.manifest.grid.hash != manifest.grid.hash) {
    throw InvalidInput(run_dir +
                       ": summary.json reports another run than manifest.json (run "
                       "`arcverify report " +
                       run_dir + "` again)");
  }
  return manifest;
}

// The README's line for each file of the table of outputs that is in the bundle.
std::string file_lines(const std::vector<ArchiveMember>& members) {
  std::string out;
  for (const ArchiveMember& member : members) {
    for (const RunOutputSpec& o : run_output_table()) {
      if (o.name == member.name) out += fmt::format("- `{}`: {}\n", o.name, o.help);
    }
  }
  return out;
}

std::string run_readme(const Manifest& m, const std::string& top, const std::string& files) {
  std::string candidates;
  for (const auto& c : m.candidates) {
    candidates += fmt::format("- `{}`: `{}`\n", c.name, Json(c.command).dump());
  }
  return fmt::format(
      "# arcverify bundle {top}\n\n"
      "A finished run of arcverify {version} (revision {revision}): grid {source} ({hash}), "
      "{cases} cases x {methods} methods, shard {k}/{n}, run on {host} from {start} to {end} by\n\n"
      "    {command}\n\n"
      "## Files\n\n"
      "{files}"
      "- `environment.json`: the machine and the build (CPU, vector features, glibc, kernel, OS, "
      "compiler flags)\n"
      "- `SHA256SUMS`: every other file's SHA-256\n\n"
      "## Check it\n\n"
      "    cd {top} && sha256sum -c SHA256SUMS\n\n"
      "## Reproduce it\n\n"
      "Build arcverify (its README: `scripts/setup-debian.sh`, then CMake), ideally at revision "
      "{revision}, then\n\n"
      "    arcverify reproduce {top}.tar.gz --out {top}-reproduced [--jobs N] [--shard K/N]\n\n"
      "It checks SHA256SUMS (exit 2 naming a changed or missing file, nothing run), re-runs "
      "every recorded case with every recorded method, option and candidate, and compares the "
      "results one by one: bit-identical, within the method's tolerance (named), or different "
      "(the fields, recorded and now). `reproduce.md`, `reproduce.html` and `reproduce.json` say "
      "which, beside the differences between environment.json and this machine. Exit 0: nothing "
      "differs beyond tolerance; 1: something does (named on stdout). Wall times are never "
      "compared.\n\n"
      "{candidate_heading}{candidates}",
      fmt::arg("top", top), fmt::arg("files", files), fmt::arg("version", m.version("arcverify")),
      fmt::arg("revision", m.version("git_revision")), fmt::arg("source", m.grid.source),
      fmt::arg("hash", m.grid.hash), fmt::arg("cases", m.grid.cases),
      fmt::arg("methods", m.methods.size()), fmt::arg("k", m.shard.k), fmt::arg("n", m.shard.n),
      fmt::arg("host", m.host), fmt::arg("start", m.start), fmt::arg("end", m.end.value_or("?")),
      fmt::arg("command", m.command),
      fmt::arg(
          "candidate_heading",
          candidates.empty() ? "" : "External candidates run by command; each must run here:\n\n"),
      fmt::arg("candidates", candidates));
}

std::string version_of(const ToolVersions& versions, const std::string& library) {
  for (const auto& [name, version] : versions) {
    if (name == library) return version;
  }
  return "?";
}

std::string paper_readme(const std::string& top, const std::string& verdict,
                         const ToolVersions& versions) {
  return fmt::format(
      "# arcverify paper bundle {top}\n\n"
      "The paper's reproduction by arcverify {version} (revision {revision}): its example "
      "against the printed values, Fig. 2 and each erratum where it bites. Its verdict:\n\n"
      "    {verdict}\n\n"
      "`environment.json` is the machine and the build that made it; `SHA256SUMS` every other "
      "file's SHA-256 (`cd {top} && sha256sum -c SHA256SUMS`).\n\n"
      "## Reproduce it\n\n"
      "    arcverify paper --out {top}-reproduced\n\n"
      "prints the verdict (exit 0: reproduced, 1: not) and writes the same files; compare them "
      "with these.\n",
      fmt::arg("top", top), fmt::arg("version", version_of(versions, "arcverify")),
      fmt::arg("revision", version_of(versions, "git_revision")), fmt::arg("verdict", verdict));
}

// The members given, then environment.json, README.md and SHA256SUMS made in a staging
// directory, packed as OUT.
BundleOutcome pack(std::vector<ArchiveMember> members, const Json& environment,
                   const std::string& readme, long long mtime, const std::string& out) {
  const std::string top = bundle_top(out);
  const ScratchDirectory staging = staging_beside(out);
  write_json_atomically(staging.path() + "/environment.json", environment);
  write_text_atomically(staging.path() + "/README.md", readme);
  members.push_back({staging.path() + "/environment.json", "environment.json"});
  members.push_back({staging.path() + "/README.md", "README.md"});
  std::string sums;
  for (const auto& m : members) sums += sha256sum_line(m.source, m.name);
  write_text_atomically(staging.path() + "/SHA256SUMS", sums);
  members.push_back({staging.path() + "/SHA256SUMS", "SHA256SUMS"});
  write_tar_gz(top, members, mtime, out);
  BundleOutcome outcome{out, top, {}};
  for (const auto& m : members) outcome.files.push_back(m.name);
  return outcome;
}

}  // namespace

std::vector<std::string> run_files() {
  std::vector<std::string> files;
  for (const RunOutputSpec& o : run_output_table()) {
    if (o.bundle != InBundle::no) files.emplace_back(o.name);
  }
  return files;
}

std::string bundle_top(const std::string& out) {
  const std::string name = fs::path(out).filename().string();
  for (const char* tail : {".tar.gz", ".tgz"}) {
    if (ends_with(name, tail)) return name.substr(0, name.size() - std::string(tail).size());
  }
  throw InvalidInput(out + ": must name a .tar.gz (or .tgz) file");
}

void check_bundle_out(const std::string& out) {
  bundle_top(out);
  if (fs::exists(out)) throw InvalidInput(out + ": exists; give a new file");
  const fs::path parent = fs::absolute(out).parent_path();
  if (!fs::is_directory(parent)) {
    throw InvalidInput(out + ": its directory " + parent.string() + " does not exist");
  }
}

BundleOutcome bundle_run(const std::string& run_dir, const std::string& out) {
  check_bundle_out(out);
  const Manifest manifest = check_run(run_dir);
  std::vector<ArchiveMember> members;
  for (const auto& f : run_files()) {
    if (fs::is_regular_file(run_dir + "/" + f)) members.push_back({run_dir + "/" + f, f});
  }
  const std::string top = bundle_top(out);
  return pack(members, environment_json(manifest.versions),
              run_readme(manifest, top, file_lines(members)), epoch_of(manifest.end.value_or("")),
              out);
}

BundleOutcome bundle_paper(const std::vector<std::string>& files, const std::string& verdict,
                           const std::string& out) {
  check_bundle_out(out);
  std::vector<ArchiveMember> members;
  for (const auto& f : files) members.push_back({f, fs::path(f).filename().string()});
  const ToolVersions versions = tool_versions();
  return pack(members, environment_json(versions), paper_readme(bundle_top(out), verdict, versions),
              epoch_of(utc_now()), out);
}

}  // namespace arcverify::bundle

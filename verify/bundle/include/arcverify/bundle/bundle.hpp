#pragma once
// `arcverify bundle`: a finished run as one archive a stranger can check and re-run. Inside, one
// directory named after the archive (run.tar.gz holds run/): every file of the table of outputs
// that a bundle carries (manifest.json, results.jsonl, the report's files), environment.json
// (environment.hpp), a README.md saying how to reproduce it, and SHA256SUMS over every other file.
#include <string>
#include <vector>

namespace arcverify::bundle {

struct BundleOutcome {
  std::string archive;             // the file written
  std::string top;                 // the directory inside it
  std::vector<std::string> files;  // the names under it, SHA256SUMS last
};

// The files of a run a bundle carries, from the table of outputs (arcverify/results/
// run_outputs.hpp): each when present, those it marks required always.
std::vector<std::string> run_files();

// Packs RUN_DIR into OUT (a name ending in .tar.gz or .tgz). Refuses with InvalidInput, before
// anything is written: OUT existing or not so named, a RUN_DIR that is missing, has no report
// (summary.json, report.md), or is incomplete (manifest not complete, results missing, a report
// that says INCOMPLETE).
BundleOutcome bundle_run(const std::string& run_dir, const std::string& out);

// The paper's reproduction (arcverify paper): `files` as write_paper lists them, all in one
// directory, packed with the same environment.json, README.md and SHA256SUMS.
BundleOutcome bundle_paper(const std::vector<std::string>& files, const std::string& verdict,
                           const std::string& out);

// What the README and the bundle say about where the archive's directory comes from: the name
// of OUT without .tar.gz or .tgz. Throws InvalidInput for any other name.
std::string bundle_top(const std::string& out);
// Refuses (InvalidInput) an OUT that bundle_top refuses, that exists, or whose directory does not.
void check_bundle_out(const std::string& out);

}  // namespace arcverify::bundle

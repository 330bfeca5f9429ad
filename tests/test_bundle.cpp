// Bundles and their reproduction: a run bundled and reproduced on the same machine reproduces
// (bit for bit where deterministic, every method within its tolerance); a changed byte is
// refused naming the file; a changed result with its checksum updated is found, at the
// tolerance's boundary (2x beyond, 0.5x within), naming the case and the method; another
// machine's environment.json is listed without changing the verdict; bad input is refused with
// one line and nothing written; a candidate that cannot run here is reported, not fatal; the
// paper packs the same way; a reproduce killed mid-sweep completes with --resume; the comparison
// gives the same verdicts whatever order and run size its files are sorted in. The archives are
// opened and checked with GNU tar and sha256sum, tools independent of the code under test.
#define BOOST_TEST_MODULE bundle
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/results/run_outputs.hpp"
#include "arcverify/sweep/grid.hpp"
#include "compare_results.hpp"
#include "test_support.hpp"

using arcverify::test::occurrences;
using arcverify::test::run_arcverify;
using arcverify::test::slurp;
using arcverify::test::TempDir;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Both regimes, the deterministic methods and the stochastic one (ISRES, seeded), small.
const char* const grid_text = R"(
[grid]
n = [3, 4]
kappa = [0.5, 4000.0]
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp", "nlopt_isres"]
)";
constexpr int grid_results = 4 * 6;
const char* const deterministic[] = {"closed_form", "paper_printed", "certified"};
constexpr double ipopt_s_max_rel = 1e-8;  // tol::method::ipopt.s_max_rel

int shell(const std::string& command) {
  return std::system(command.c_str());
}

// One run, reported and bundled, shared by the suite (each case works on copies).
struct Bundled {
  TempDir t;
  std::string run, archive;
  Bundled() {
    std::ofstream(t.path + "/grid.toml") << grid_text;
    run = t.path + "/run";
    archive = t.path + "/run.tar.gz";
    const auto r = run_arcverify("run -q -j 2 --grid " + t.path + "/grid.toml --out " + run);
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
    const auto b = run_arcverify("bundle " + run + " --out " + archive);
    BOOST_TEST_REQUIRE(b.exit_code == 0, b.err);
  }
};
Bundled& bundled() {
  static Bundled b;
  return b;
}

// The bundle extracted by GNU tar into DIR/run.
std::string unpack(const std::string& archive, const std::string& dir) {
  fs::create_directories(dir);
  BOOST_TEST_REQUIRE(shell("tar -xzf '" + archive + "' -C '" + dir + "'") == 0);
  return dir + "/run";
}
// DIR/run packed again by GNU tar as DIR/NAME.tar.gz, SHA256SUMS remade by sha256sum first
// when `resum`.
std::string repack(const std::string& dir, const std::string& name, bool resum) {
  if (resum) {
    BOOST_TEST_REQUIRE(shell("cd '" + dir +
                             "/run' && sha256sum $(cut -c67- SHA256SUMS) > S && "
                             "mv S SHA256SUMS") == 0);
  }
  const std::string archive = dir + "/" + name + ".tar.gz";
  BOOST_TEST_REQUIRE(shell("tar -czf '" + archive + "' -C '" + dir + "' run") == 0);
  return archive;
}

// Replaces the first occurrence of `from` by `to` in the file; fails the test when absent.
void replace_in(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = slurp(path);
  const auto at = text.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos, path << " holds no " << from);
  text.replace(at, from.size(), to);
  std::ofstream(path, std::ios::trunc) << text;
}

// The recorded ipopt line of the first case with its s_max scaled by (1 + rel), rewritten in
// DIR/run/results.jsonl; returns the case id.
std::string scale_ipopt_s_max(const std::string& dir, double rel) {
  const std::string path = dir + "/run/results.jsonl";
  std::ifstream in(path);
  std::string text, line, case_id;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    if (case_id.empty() && j["method"] == "ipopt") {
      case_id = j["case_id"];
      j["s_max"] = j["s_max"].get<double>() * (1 + rel);
      line = j.dump();
    }
    text += line + "\n";
  }
  std::ofstream(path, std::ios::trunc) << text;
  return case_id;
}

json reproduce_json(const std::string& out) {
  return json::parse(slurp(out + "/reproduce.json"));
}

// A refusal: exit 2, exactly one line on stderr naming `what`, `never` never made.
void expect_refused(const arcverify::test::Run& r, const std::string& what,
                    const std::string& never) {
  BOOST_TEST(r.exit_code == 2, r.out << r.err);
  BOOST_TEST(occurrences(r.err, "\n") == 1u, r.err);
  BOOST_TEST(r.err.find(what) != std::string::npos, "'" << what << "' not in: " << r.err);
  BOOST_TEST(!fs::exists(never), never << " was written");
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_bundle_is_one_directory_that_sha256sum_checks) {
  const Bundled& b = bundled();
  TempDir t;
  const std::string dir = unpack(b.archive, t.path);
  for (const char* f : {"manifest.json", "results.jsonl", "summary.json", "report.md",
                        "report.html", "environment.json", "README.md", "SHA256SUMS"}) {
    BOOST_TEST(fs::is_regular_file(dir + "/" + f), f << " not in the bundle");
  }
  BOOST_TEST(std::distance(fs::directory_iterator(t.path), {}) == 1, "more than run/ at the top");
  BOOST_TEST(shell("cd '" + dir + "' && sha256sum --quiet -c SHA256SUMS") == 0);
  BOOST_TEST(occurrences(slurp(dir + "/SHA256SUMS"), "\n") ==
             static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {})) - 1);
  const json env = json::parse(slurp(dir + "/environment.json"));
  for (const char* key : {"versions", "cpu", "build", "libc", "kernel", "os"}) {
    BOOST_TEST(env.contains(key), key << " not in environment.json");
  }
  BOOST_TEST(env["build"]["vector_features"]["fp_contract"] == "off");
  BOOST_TEST(env["versions"] == json::parse(slurp(b.run + "/manifest.json"))["versions"]);
  BOOST_TEST(slurp(dir + "/README.md").find("arcverify reproduce run.tar.gz") != std::string::npos);
}

// The table of outputs (arcverify/results/run_outputs.hpp) is what the run writes, the bundle
// carries and both commands' help lists: every entry is in each, so an entry added to the table
// is checked here too. profiles.csv, which bundles and the help once left out, by name.
BOOST_AUTO_TEST_CASE(every_output_of_the_table_is_written_bundled_and_in_the_help) {
  using arcverify::InBundle;
  using arcverify::OutputWriter;
  const Bundled& b = bundled();
  TempDir t;
  const std::string dir = unpack(b.archive, t.path);
  const std::string readme = slurp(dir + "/README.md");
  const auto report_help = run_arcverify("report --help");
  const auto bundle_help = run_arcverify("bundle --help");
  std::size_t by_report = 0;
  for (const auto& o : arcverify::run_output_table()) {
    const std::string name(o.name);
    BOOST_TEST(fs::is_regular_file(b.run + "/" + name), name << " not written by run");
    for (const auto* help : {&report_help.out, &bundle_help.out}) {
      BOOST_TEST(help->find(name + " ") != std::string::npos, name << " not in: " << *help);
      BOOST_TEST(help->find(std::string(o.help)) != std::string::npos, o.help);
    }
    if (o.bundle != InBundle::no) {
      BOOST_TEST_REQUIRE(fs::is_regular_file(dir + "/" + name), name << " not in the bundle");
      BOOST_TEST(slurp(dir + "/" + name) == slurp(b.run + "/" + name), name << " changed");
      BOOST_TEST(readme.find("- `" + name + "`: " + std::string(o.help)) != std::string::npos,
                 name << " not in README.md: " << readme);
    }
    by_report += o.writer == OutputWriter::report ? 1 : 0;
  }
  // report.md, report.html, results.csv, summary.json, junit.xml, profiles.csv
  BOOST_TEST(by_report == 6u);
  BOOST_TEST(report_help.out.find("write summary.json, report.md, report.html, results.csv, "
                                  "junit.xml, profiles.csv.") != std::string::npos,
             report_help.out);
  BOOST_TEST(slurp(dir + "/profiles.csv").rfind("method,profile,x,fraction,lo,hi\n", 0) == 0u);
  BOOST_TEST(occurrences(slurp(dir + "/SHA256SUMS"), "  profiles.csv\n") == 1u);
}

BOOST_AUTO_TEST_CASE(bundle_then_reproduce_on_the_same_machine_reproduces) {
  const Bundled& b = bundled();
  TempDir t;
  const auto r = run_arcverify("reproduce -q -j 2 " + b.archive + " --out " + t.path + "/again");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("REPRODUCED") == 0, r.out);
  const json j = reproduce_json(t.path + "/again");
  BOOST_TEST(j["identical"].get<int>() + j["within_tolerance"].get<int>() == grid_results);
  BOOST_TEST(j["differ"] == 0);
  BOOST_TEST(j["missing"] == 0);
  for (const char* m : deterministic) BOOST_TEST(j["methods"][m]["identical"] == 4, m);
  BOOST_TEST(j["methods"]["nlopt_isres"]["differ"] == 0);
  BOOST_TEST(j["environment_differences"].empty(), j["environment_differences"].dump());
  for (const char* f : {"reproduce.md", "reproduce.html", "results.jsonl", "manifest.json"}) {
    BOOST_TEST(fs::is_regular_file(t.path + "/again/" + f), f);
  }
  BOOST_TEST(shell("xmllint --noout '" + t.path + "/again/reproduce.html'") == 0);
}

BOOST_AUTO_TEST_CASE(a_changed_byte_or_a_missing_file_is_refused_naming_it) {
  const Bundled& b = bundled();
  TempDir t;
  const std::string dir = unpack(b.archive, t.path);
  std::string text = slurp(dir + "/results.jsonl");
  text[text.size() / 2] = text[text.size() / 2] == '1' ? '2' : '1';
  std::ofstream(dir + "/results.jsonl", std::ios::trunc) << text;
  const std::string changed = repack(t.path, "changed", false);
  expect_refused(run_arcverify("reproduce -q " + changed + " --out " + t.path + "/x"),
                 "results.jsonl", t.path + "/x");
  fs::remove(dir + "/results.jsonl");
  const std::string missing = repack(t.path, "missing", false);
  expect_refused(run_arcverify("reproduce -q " + missing + " --out " + t.path + "/y"),
                 "results.jsonl", t.path + "/y");
  BOOST_TEST(std::distance(fs::directory_iterator(t.path), {}) == 3, "a partial directory left");
}

BOOST_AUTO_TEST_CASE(a_changed_result_is_judged_at_its_tolerance_naming_case_and_method) {
  const Bundled& b = bundled();
  for (const double factor : {2.0, 0.5}) {
    TempDir t;
    const std::string dir = unpack(b.archive, t.path);
    const std::string id = scale_ipopt_s_max(t.path, factor * ipopt_s_max_rel);
    const std::string archive = repack(t.path, "edited", true);
    const auto r = run_arcverify("reproduce -q " + archive + " --out " + t.path + "/again");
    const json j = reproduce_json(t.path + "/again");
    if (factor > 1) {
      BOOST_TEST(r.exit_code == 1, r.out << r.err);
      BOOST_TEST(r.out.find("case " + id + " method ipopt: s_max:") != std::string::npos, r.out);
      BOOST_TEST(j["differ"] == 1);
      BOOST_TEST(j["differences"][0]["fields"][0]["tolerance"].get<std::string>().find(
                     "s_max_rel = 1e-08") == 0);
    } else {
      BOOST_TEST(r.exit_code == 0, r.out << r.err);
      BOOST_TEST(j["differ"] == 0);
      BOOST_TEST(j["within_tolerance"].get<int>() >= 1);
      bool listed = false;
      for (const auto& d : j["differences"]) {
        listed = listed || (d["case_id"] == id && d["method"] == "ipopt" &&
                            d["agreement"] == "within_tolerance");
      }
      BOOST_TEST(listed, j["differences"].dump());
    }
  }
}

BOOST_AUTO_TEST_CASE(another_machines_environment_is_listed_and_the_verdict_unchanged) {
  const Bundled& b = bundled();
  TempDir t;
  const std::string dir = unpack(b.archive, t.path);
  const std::string env_path = dir + "/environment.json";
  json env = json::parse(slurp(env_path));
  const std::string here_model = env["cpu"]["model"];
  env["cpu"]["model"] = "Elsewhere CPU @ 9.9GHz";
  env["cpu"]["flags"] = env["cpu"]["flags"].get<std::string>() + " elsewhere_only_flag";
  env["libc"]["glibc"] = "2.17";
  env["build"]["vector_features"]["fma"] = !env["build"]["vector_features"]["fma"].get<bool>();
  std::ofstream(env_path, std::ios::trunc) << env.dump(2);
  const std::string archive = repack(t.path, "elsewhere", true);
  const auto r = run_arcverify("reproduce -q " + archive + " --out " + t.path + "/again");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  const json j = reproduce_json(t.path + "/again");
  BOOST_TEST(j["differ"] == 0);
  std::map<std::string, json> by_key;
  for (const auto& d : j["environment_differences"]) by_key[d["key"]] = d;
  BOOST_TEST(by_key.size() == 4u, j["environment_differences"].dump());
  BOOST_TEST(by_key["cpu.model"]["recorded"] == "Elsewhere CPU @ 9.9GHz");
  BOOST_TEST(by_key["cpu.model"]["here"] == here_model);
  BOOST_TEST(by_key["cpu.flags"]["recorded"] == "only recorded: elsewhere_only_flag");
  BOOST_TEST(by_key["libc.glibc"]["recorded"] == "2.17");
  BOOST_TEST(by_key.count("build.vector_features.fma") == 1u);
  BOOST_TEST(slurp(t.path + "/again/reproduce.md").find("Elsewhere CPU") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_candidate_that_cannot_run_here_is_reported_not_fatal) {
  TempDir t;
  const std::string script = t.path + "/mine.py";
  fs::copy(ARCVERIFY_SOURCE_DIR "/examples/candidates/closed_form_raw.py", script);
  std::ofstream(t.path + "/grid.toml") << grid_text;
  const auto r = run_arcverify("run -q -j 2 --grid " + t.path + "/grid.toml --methods " +
                               "closed_form --candidate 'mine=python3 " + script + "' --out " +
                               t.path + "/run");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  BOOST_TEST_REQUIRE(
      run_arcverify("bundle " + t.path + "/run --out " + t.path + "/c.tar.gz").exit_code == 0);
  fs::remove(script);
  const auto again = run_arcverify("reproduce -q " + t.path + "/c.tar.gz --out " + t.path + "/o");
  BOOST_TEST(again.exit_code == 0, again.out << again.err);
  BOOST_TEST(again.out.find("REPRODUCED IN PART") == 0, again.out);
  BOOST_TEST(again.out.find("cannot run here: mine:") != std::string::npos, again.out);
  const json j = reproduce_json(t.path + "/o");
  BOOST_TEST(j["identical"] == 4);
  BOOST_TEST(j["missing"] == 4);
  BOOST_TEST(j["methods"]["mine"]["missing"] == 4);
  BOOST_TEST(j["unavailable_candidates"].size() == 1u);
}

// `arcverify reproduce -q -j 1 ARCHIVE --out OUT` started as a child of the test, killed with
// SIGKILL once its results.jsonl holds `at_least` lines and before it holds `before`; false
// when it finished first.
bool kill_reproduce_mid_sweep(const std::string& archive, const std::string& out,
                              std::size_t at_least, std::size_t before) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(ARCVERIFY_EXE, "arcverify", "reproduce", "-q", "-j", "1", archive.c_str(), "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::size_t lines = 0;
  for (int tries = 0; tries < 6000 && lines < at_least; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    lines =
        occurrences(fs::exists(out + "/results.jsonl") ? slurp(out + "/results.jsonl") : "", "\n");
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && lines >= at_least && lines < before;
}

BOOST_AUTO_TEST_CASE(a_reproduce_killed_mid_sweep_completes_with_resume) {
  TempDir t;
  // ISRES (seeded) is slow enough a result to be killed among them.
  std::ofstream(t.path + "/grid.toml") << "[grid]\nn = [3, 4, 5, 6]\nkappa = { linspace = [0.5, "
                                          "40.0, 8] }\ntf = [1.0]\nc = [1.0]\n[run]\nmethods = "
                                          "[\"closed_form\", \"nlopt_isres\"]\n";
  constexpr std::size_t results = std::size_t{32} * 2;
  const std::string run = t.path + "/run", archive = t.path + "/r.tar.gz", out = t.path + "/o";
  BOOST_TEST_REQUIRE(
      run_arcverify("run -q -j 2 --grid " + t.path + "/grid.toml --out " + run).exit_code == 0);
  BOOST_TEST_REQUIRE(run_arcverify("bundle " + run + " --out " + archive).exit_code == 0);
  BOOST_TEST_REQUIRE(kill_reproduce_mid_sweep(archive, out, 4, results));
  // Without --resume the directory is refused, with the way out named.
  const auto refused = run_arcverify("reproduce -q " + archive + " --out " + out);
  BOOST_TEST(refused.exit_code == 2);
  BOOST_TEST(refused.err.find("--resume") != std::string::npos, refused.err);
  // Another bundle's reproduction is not completed from this one's directory.
  const auto other = run_arcverify("reproduce -q --resume " + bundled().archive + " --out " + out);
  BOOST_TEST(other.exit_code == 2, other.out << other.err);
  BOOST_TEST(other.err.find("holds no reproduction of") != std::string::npos, other.err);
  const auto r = run_arcverify("reproduce -q -j 2 --resume " + archive + " --out " + out);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  const json j = reproduce_json(out);
  BOOST_TEST(
      j["identical"].get<std::size_t>() + j["within_tolerance"].get<std::size_t>() == results,
      j.dump());
  BOOST_TEST(j["differ"] == 0);
  BOOST_TEST(j["missing"] == 0);
  // Every result once (a second one is refused by the comparison), and the resume recorded.
  BOOST_TEST(occurrences(slurp(out + "/results.jsonl"), "\n") == results);
  BOOST_TEST(json::parse(slurp(out + "/manifest.json"))["resumed"].size() == 1u);
  BOOST_TEST(!fs::exists(out + "/.reproduce-sort"));
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_with_one_line_and_nothing_written) {
  const Bundled& b = bundled();
  TempDir t;
  const std::string out = t.path + "/b.tar.gz";
  expect_refused(run_arcverify("bundle " + t.path + "/no-such-run --out " + out), "no-such-run",
                 out);
  // A run without its report, then an incomplete one.
  const std::string bare = t.path + "/bare";
  fs::create_directories(bare);
  for (const char* f : {"manifest.json", "results.jsonl"})
    fs::copy(b.run + "/" + f, bare + "/" + f);
  expect_refused(run_arcverify("bundle " + bare + " --out " + out), "summary.json", out);
  for (const char* f : {"summary.json", "report.md"}) fs::copy(b.run + "/" + f, bare + "/" + f);
  replace_in(bare + "/manifest.json", "\"complete\": true", "\"complete\": false");
  expect_refused(run_arcverify("bundle " + bare + " --out " + out), "incomplete", out);
  // An existing --out is left as it was; a name that is not .tar.gz is refused.
  std::ofstream(out) << "mine";
  const auto existing = run_arcverify("bundle " + b.run + " --out " + out);
  BOOST_TEST(existing.exit_code == 2);
  BOOST_TEST(slurp(out) == "mine");
  expect_refused(run_arcverify("bundle " + b.run + " --out " + t.path + "/b.zip"), ".tar.gz",
                 t.path + "/b.zip");
  fs::create_directories(t.path + "/taken");
  const auto taken = run_arcverify("reproduce " + b.archive + " --out " + t.path + "/taken");
  BOOST_TEST(taken.exit_code == 2);
  BOOST_TEST(fs::is_empty(t.path + "/taken"));
  expect_refused(run_arcverify("reproduce " + t.path + "/none.tar.gz --out " + t.path + "/z"),
                 "none.tar.gz", t.path + "/z");
  expect_refused(run_arcverify("reproduce " + out + " --out " + t.path + "/z"), "b.tar.gz",
                 t.path + "/z");
}

BOOST_AUTO_TEST_CASE(the_paper_packs_the_same_way) {
  TempDir t;
  const auto r =
      run_arcverify("paper --out " + t.path + "/paper --bundle " + t.path + "/paper.tar.gz");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  fs::create_directories(t.path + "/x");
  BOOST_TEST_REQUIRE(shell("tar -xzf '" + t.path + "/paper.tar.gz' -C '" + t.path + "/x'") == 0);
  const std::string dir = t.path + "/x/paper";
  for (const char* f : {"paper.md", "paper.html", "environment.json", "README.md", "SHA256SUMS"}) {
    BOOST_TEST(fs::is_regular_file(dir + "/" + f), f << " not in the paper's bundle");
  }
  BOOST_TEST(shell("cd '" + dir + "' && sha256sum --quiet -c SHA256SUMS") == 0);
  BOOST_TEST(slurp(dir + "/paper.md") == slurp(t.path + "/paper/paper.md"));
  // reproduce knows it is not a run's bundle.
  expect_refused(run_arcverify("reproduce " + t.path + "/paper.tar.gz --out " + t.path + "/z"),
                 "arcverify paper", t.path + "/z");
}

// reproduce's comparison (verify/bundle/src/compare_results.hpp) on files written here: lines
// in any order, sorted on disk in runs of any size (one line a run, past the merge's fan-in, or
// one run for the file), must give the verdicts the pairs call for, whatever the order.
namespace {

namespace bd = arcverify::bundle::detail;
using arcverify::bundle::Agreement;
using arcverify::bundle::Reproduction;

// 75 cases x 2 methods: 150 pairs, more than limits::reproduce_merge_fan_in runs of one line.
const char* const stream_grid_text = R"(
[grid]
n = [3, 4, 5]
kappa = { linspace = [1.0, 25.0, 25] }
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
)";
constexpr double closed_form_s_max_rel = arcverify::tol::method::closed_form.s_max_rel;

// A result line as the sweep writes it (verify/results), its s_max set, every other number 0.
std::string line_of(const arcverify::Problem& problem, const std::string& method, double s_max) {
  arcverify::MethodResult r;
  r.method = method;
  r.status = arcverify::Status::ok;
  r.s_max = s_max;
  return arcverify::result_line(arcverify::case_id(problem), problem, r).dump();
}

struct StreamFiles {
  TempDir t;
  arcverify::Grid grid = arcverify::parse_grid(stream_grid_text, "stream.toml");
  std::vector<std::string> recorded, now;  // lines, in grid order before the edits below
  // Edits by (case, method index): case 4's closed_form missing here, case 7's certified missing
  // in the record, case 10's closed_form 2x its tolerance away, case 13's 0.5x.
  StreamFiles() {
    for (std::size_t c = 0; c < grid.cases.size(); ++c) {
      for (const std::string& m : grid.methods) {
        const double s = 1.0 + static_cast<double>(c);
        recorded.push_back(line_of(grid.cases[c].problem, m, s));
        const bool cf = m == "closed_form";
        if (cf && c == 4) continue;
        const double rel = cf && c == 10   ? 2 * closed_form_s_max_rel
                           : cf && c == 13 ? 0.5 * closed_form_s_max_rel
                                           : 0.0;
        now.push_back(line_of(grid.cases[c].problem, m, s * (1 + rel)));
      }
    }
    recorded.erase(recorded.begin() + std::ptrdiff_t{7 * 2 + 1});
    // Results of no pair of the grid, on both sides: passed over.
    recorded.push_back(line_of({9, 1.0, 1.0, 1.0}, "closed_form", 1.0));
    now.push_back(line_of(grid.cases[0].problem, "ipopt", 1.0));
  }
  // The lines written to NAME, shuffled by a fixed seed when `shuffle`; `tail` appended as is.
  std::string write(const std::string& name, std::vector<std::string> lines, bool shuffle,
                    const std::string& tail = "") const {
    if (shuffle) std::shuffle(lines.begin(), lines.end(), std::mt19937(7));
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    return arcverify::test::write_file(t.path, name, text + tail);
  }
  Reproduction compare(const std::string& a, const std::string& b, arcverify::Shard shard,
                       std::size_t run_bytes) const {
    Reproduction r;
    r.shard = shard;
    bd::compare_results(r, grid, a, b, t.path, run_bytes);
    BOOST_TEST(!fs::exists(t.path + "/.reproduce-sort"), "the sorted runs were left");
    return r;
  }
};

long long in_shard_count(const arcverify::Shard& s, std::initializer_list<std::size_t> cases) {
  long long k = 0;
  for (std::size_t c : cases) k += arcverify::in_shard(c, s) ? 1 : 0;
  return k;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(streaming_comparison)

BOOST_AUTO_TEST_CASE(every_order_and_run_size_gives_the_same_verdicts) {
  const StreamFiles f;
  const std::string rec = f.write("recorded.jsonl", f.recorded, false);
  const std::string now = f.write("now.jsonl", f.now, true);
  const std::string rec_shuffled = f.write("recorded_shuffled.jsonl", f.recorded, true);
  json first;
  for (const std::size_t run_bytes : {std::size_t{1}, std::size_t{300}, std::size_t{1} << 20}) {
    for (const std::string& a : {rec, rec_shuffled}) {
      const Reproduction r = f.compare(a, now, {1, 1}, run_bytes);
      BOOST_TEST(r.counts.identical == 146);
      BOOST_TEST(r.counts.missing == 2);
      BOOST_TEST(r.counts.differ == 1);
      BOOST_TEST(r.counts.within_tolerance == 1);
      BOOST_TEST(r.per_method.at("closed_form").missing == 1);
      BOOST_TEST(r.per_method.at("certified").missing == 1);
      BOOST_TEST_REQUIRE(r.differences.size() == 4u);
      BOOST_TEST(r.differences[0].case_id == f.grid.cases[10].id());
      BOOST_TEST((r.differences[0].agreement == Agreement::differ));
      // Missing in case order: case 4's (here), then case 7's (recorded).
      BOOST_TEST(r.differences[1].case_id == f.grid.cases[4].id());
      BOOST_TEST(r.differences[1].fields[0].recorded == "present");
      BOOST_TEST(r.differences[2].case_id == f.grid.cases[7].id());
      BOOST_TEST(r.differences[2].fields[0].recorded == "none");
      BOOST_TEST(r.differences[3].case_id == f.grid.cases[13].id());
      json listed = json::array();
      for (const auto& d : r.differences) listed.push_back({d.case_id, d.method, d.fields.size()});
      if (first.is_null()) first = listed;
      BOOST_TEST(listed == first, "run_bytes " << run_bytes << ": " << listed.dump());
    }
  }
}

BOOST_AUTO_TEST_CASE(a_shard_compares_its_cases_only) {
  const StreamFiles f;
  const std::string rec = f.write("recorded.jsonl", f.recorded, true);
  const std::string now = f.write("now.jsonl", f.now, true);
  for (const arcverify::Shard s : {arcverify::Shard{1, 3}, arcverify::Shard{2, 3},
                                   arcverify::Shard{3, 3}, arcverify::Shard{2, 4}}) {
    const Reproduction r = f.compare(rec, now, s, 200);
    long long cases = 0;
    for (std::size_t c = 0; c < f.grid.cases.size(); ++c)
      cases += arcverify::in_shard(c, s) ? 1 : 0;
    const long long pairs = 2 * cases;
    const long long missing = in_shard_count(s, {4, 7});
    const long long differ = in_shard_count(s, {10});
    const long long within = in_shard_count(s, {13});
    BOOST_TEST(r.counts.missing == missing, s.k << "/" << s.n);
    BOOST_TEST(r.counts.differ == differ, s.k << "/" << s.n);
    BOOST_TEST(r.counts.within_tolerance == within, s.k << "/" << s.n);
    BOOST_TEST(r.counts.identical == pairs - missing - differ - within, s.k << "/" << s.n);
  }
}

BOOST_AUTO_TEST_CASE(a_torn_last_line_is_absent_and_a_pair_twice_is_refused) {
  const StreamFiles f;
  const std::string rec = f.write("recorded.jsonl", f.recorded, false);
  // The now side's last line torn off in the middle (a kill): that pair counts missing.
  std::vector<std::string> lines = f.now;
  const std::string last = lines.back() == line_of(f.grid.cases[0].problem, "ipopt", 1.0)
                               ? lines[lines.size() - 2]
                               : lines.back();
  lines.erase(std::find(lines.begin(), lines.end(), last));
  const std::string torn = f.write("torn.jsonl", lines, false, last.substr(0, last.size() / 2));
  const Reproduction r = f.compare(rec, torn, {1, 1}, 300);
  BOOST_TEST(r.counts.missing == 3);
  lines.push_back(lines.front());
  const std::string twice = f.write("twice.jsonl", lines, true);
  try {
    f.compare(rec, twice, {1, 1}, 300);
    BOOST_TEST(false, "a pair given twice was taken");
  } catch (const arcverify::InvalidInput& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("twice.jsonl: a second result for case " + f.grid.cases[0].id() +
                         " method closed_form") != std::string::npos,
               what);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// Bundles and their reproduction: a run bundled and reproduced on the same machine reproduces
// (bit for bit where deterministic, every method within its tolerance); a changed byte is
// refused naming the file; a changed result with its checksum updated is found, at the
// tolerance's boundary (2x beyond, 0.5x within), naming the case and the method; another
// machine's environment.json is listed without changing the verdict; bad input is refused with
// one line and nothing written; a candidate that cannot run here is reported, not fatal; the
// paper packs the same way. The archives are opened and checked with GNU tar and sha256sum,
// tools independent of the code under test.
#define BOOST_TEST_MODULE bundle
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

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

// External candidates (docs/design.md §6): the shipped examples pass (Python, C) or earn their
// flags (the formula as printed); each way of misbehaving costs only its own cases; a claim is
// judged at its tolerance; what a candidate says stays text in every output; bad --candidate input
// is refused with exit 2 and nothing written.
#define BOOST_TEST_MODULE candidates
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <map>
#include <thread>
#include <tuple>

#include "arcverify/candidates/candidate_protocol.hpp"
#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/compare/check_tolerances.hpp"
#include "test_support.hpp"

using namespace arcverify;
using namespace arcverify::test;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string source = ARCVERIFY_SOURCE_DIR;
const std::string python_example = "python3 " + source + "/examples/candidates/closed_form_raw.py";
const std::string printed_example = "python3 " + source + "/examples/candidates/printed_formula.py";
const std::string misbehave = source + "/tests/candidates/misbehave.py";

// 12 cases over both regimes and the three radii of c; 4 of them with n = 4.
const char* const grid_text = R"(
[grid]
n = [3, 4, 7]
kappa = [0.5, 1e4]
tf = [1.0, 5.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
)";

std::string grid_file(const TempDir& t, const std::string& extra = "",
                      const std::string& name = "grid.toml") {
  return write_file(t.path, name, grid_text + extra);
}

// The candidate's results by case id.
std::map<std::string, json> results_of(const std::string& dir, const std::string& method) {
  std::map<std::string, json> out;
  std::ifstream in(dir + "/results.jsonl");
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line);
    if (j["method"] == method) out[j["case_id"].get<std::string>()] = j;
  }
  return out;
}

std::string text_of(const std::map<std::string, int>& kinds) {
  std::string out;
  for (const auto& [k, n] : kinds) out += k + " " + std::to_string(n) + "; ";
  return out;
}

std::map<std::string, int> new_flags_by_kind(const std::string& dir, const std::string& method) {
  std::map<std::string, int> out;
  const json summary = json::parse(slurp(dir + "/summary.json"));
  for (const auto& f : summary["flags"])
    if (f["method"] == method && !f["known"].get<bool>()) ++out[f["kind"].get<std::string>()];
  return out;
}

// The hang costs case_timeout_s a case, so the hang runs with 2 s; the rest with the default
// 10 s, and every run with a hello timeout (2 s) that the slow hello passes but a start on a
// loaded machine does not.
std::string grid_with_bad(const std::string& mode) {
  return "[candidates.bad]\ncommand = [\"python3\", \"" + misbehave + "\", \"" + mode + "\"]\n" +
         (mode == "hang" ? "case_timeout_s = 2.0\n" : "") +
         (mode == "slow_hello" ? "hello_timeout_s = 2.0\n" : "");
}

// A sleep time no other process uses: the command line `sleep SECONDS` then names the one
// misbehave.py's orphan mode started.
std::string unique_seconds(int k) {
  return "1000." + std::to_string(getpid()) + std::to_string(k);
}

// Alive, not a zombie: its /proc/PID/stat state (after the command's closing parenthesis).
bool alive(const fs::path& proc_dir, std::string* stat_out = nullptr) {
  const std::string stat = slurp((proc_dir / "stat").string());
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return false;
  if (stat_out) *stat_out = stat.substr(close + 2);
  return stat[close + 2] != 'Z';
}

// The living processes whose command line is `sleep SECONDS`, or (pgid > 0) whose process
// group is pgid.
std::vector<std::string> living(const std::string& seconds, pid_t pgid = 0) {
  std::vector<std::string> out;
  const std::string cmdline = std::string("sleep") + '\0' + seconds + '\0';
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string rest;
    if (!alive(entry.path(), &rest)) continue;
    int ppid = 0, group = 0;
    char state = 0;
    const bool in_group = pgid > 0 &&
                          std::sscanf(rest.c_str(), "%c %d %d", &state, &ppid, &group) == 3 &&
                          group == pgid;
    if (in_group || slurp((entry.path() / "cmdline").string()) == cmdline) out.push_back(name);
  }
  return out;
}

// Waits (up to 10 s) for a SIGKILL already sent to be delivered and the killed to be reaped
// by whoever inherited them; returns who is still alive.
std::vector<std::string> still_living(const std::string& seconds, pid_t pgid = 0) {
  for (int i = 0; i < 1000 && !living(seconds, pgid).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return living(seconds, pgid);
}

std::string joined(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& x : list) out += x + " ";
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(examples)

BOOST_AUTO_TEST_CASE(the_python_and_c_examples_pass_and_the_manifest_records_them) {
  TempDir t;
  const auto r = run_arcverify("run -q --grid " + grid_file(t) + " --out " + t.path +
                               "/run --candidate 'mine=" + python_example +
                               "' --candidate c=" + ARCVERIFY_C_CANDIDATE);
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("candidate mine: PASS: 12 results, no new flags") != std::string::npos,
             r.out);
  BOOST_TEST(r.out.find("candidate c: PASS: 12 results") != std::string::npos, r.out);
  for (const char* m : {"mine", "c"}) {
    const auto results = results_of(t.path + "/run", m);
    BOOST_TEST(results.size() == 12u, m);
    for (const auto& [id, j] : results) {
      BOOST_TEST(j["status"] == "ok", m << " " << id);
      BOOST_TEST(j.contains("claimed_s_max"), m << " " << id);
    }
  }
  const json manifest = json::parse(slurp(t.path + "/run/manifest.json"));
  BOOST_TEST_REQUIRE(manifest["candidates"].size() == 2u);
  BOOST_TEST(manifest["candidates"][0]["hello"]["name"] == "closed_form_raw.py");
  BOOST_TEST(manifest["candidates"][0]["hello"]["version"] == "1.0");
  BOOST_TEST(manifest["candidates"][0]["command"][0] == "python3");
  BOOST_TEST(manifest["candidates"][1]["hello"]["name"] == "closed_form.c");
  const std::string junit = slurp(t.path + "/run/junit.xml");
  BOOST_TEST(junit.find("<testsuite name=\"arcverify.mine\"") != std::string::npos);
  BOOST_TEST(junit.find("<testsuite name=\"arcverify.c\"") != std::string::npos);
  // The recorded grid (with command-line candidates) is the one a resume expands to.
  const auto resumed = run_arcverify("sweep -q --resume --grid " + t.path + "/grid.toml --out " +
                                     t.path + "/run --candidate 'mine=" + python_example +
                                     "' --candidate c=" + ARCVERIFY_C_CANDIDATE);
  BOOST_TEST(resumed.exit_code == 0, resumed.err);
  BOOST_TEST(resumed.err.find("0 results written") != std::string::npos, resumed.err);
}

BOOST_AUTO_TEST_CASE(the_formula_as_printed_earns_its_flags_and_exit_1) {
  TempDir t;
  const auto r = run_arcverify("run -q --grid " + grid_file(t) + " --out " + t.path +
                               "/run --candidate 'printed=" + printed_example + "'");
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(r.out.find("candidate printed: FAIL: ") != std::string::npos, r.out);
  const auto kinds = new_flags_by_kind(t.path + "/run", "printed");
  // The sign erratum makes every s_max negative: every case is an s_max and lambda error.
  BOOST_TEST(kinds.at("s_max_error") == 12);
  BOOST_TEST(kinds.at("lambda2_error") == 12);
  BOOST_TEST(kinds.count("claim") == 0u);  // it claims what its coefficients give
  BOOST_TEST(r.out.find("s_max_error 12") != std::string::npos, r.out);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(misbehaving)

// Each mode misbehaves on the 4 cases with n = 4 only: those cost their status and message,
// the other 8 are ok (the candidate was restarted where it had to be).
BOOST_AUTO_TEST_CASE(each_misbehaviour_costs_only_its_own_cases) {
  const std::map<std::string, std::pair<std::string, std::string>> expected = {
      {"crash",
       {"crashed",
        "it exited with code 3 before its response; stderr: misbehave: "
        "crashing on purpose"}},
      {"hang", {"timeout", "no response within 2 s"}},
      {"garbage",
       {"failed", "not a JSON object instead of its response: 'this is not <json> | at all'"}},
      {"wrong_id", {"failed", "answered id 'not-n4_"}},
      {"failed", {"failed", "the candidate failed: cannot do n = 4"}},
  };
  for (const auto& [mode, want] : expected) {
    TempDir t;
    const auto r = run_arcverify("run -q --grid " + grid_file(t, grid_with_bad(mode)) + " --out " +
                                 t.path + "/run");
    BOOST_TEST(r.exit_code == 1, mode << ": " << r.err);
    const auto results = results_of(t.path + "/run", "bad");
    BOOST_TEST_REQUIRE(results.size() == 12u, mode);
    for (const auto& [id, j] : results) {
      if (id.rfind("n4_", 0) == 0) {
        BOOST_TEST(j["status"] == want.first, mode << " " << id << ": " << j["status"]);
        BOOST_TEST(j["message"].get<std::string>().find(want.second) != std::string::npos,
                   mode << " " << id << ": " << j["message"]);
      } else {
        BOOST_TEST(j["status"] == "ok", mode << " " << id << ": " << j["message"]);
      }
    }
    const auto kinds = new_flags_by_kind(t.path + "/run", "bad");
    BOOST_TEST(kinds == (std::map<std::string, int>{{"status", 4}}),
               mode << ": " << text_of(kinds));
  }
}

BOOST_AUTO_TEST_CASE(a_candidate_that_fails_its_hello_is_refused_before_anything_is_written) {
  TempDir t;
  const auto r = run_arcverify("run -q --grid " + grid_file(t, grid_with_bad("slow_hello")) +
                               " --out " + t.path + "/run");
  BOOST_TEST(r.exit_code == 2, r.err);
  BOOST_TEST(r.err.find("candidate 'bad' (python3) failed its hello: no hello within 2 s") !=
                 std::string::npos,
             r.err);
  BOOST_TEST(!fs::exists(t.path + "/run"));
}

// A candidate that starts a child (which inherits its stdout, so that no EOF comes) and exits at
// a request is said to have exited, at once: with a case timeout of 60 s, a wait for the EOF
// would be "no response within 60 s". And its process group, the child with it, is gone.
BOOST_AUTO_TEST_CASE(a_candidate_that_exits_without_answering_is_said_so_and_its_group_ends) {
  const std::string seconds = unique_seconds(1);
  CandidateSpec spec;
  spec.name = "orphan_in_process";
  spec.command = {"python3", misbehave, "orphan=" + seconds};
  spec.case_timeout_s = 60.0;
  const MethodResult r = run_candidate(spec, Problem{4, 5.0, 1.0, 1.0});
  BOOST_TEST((r.status == Status::crashed), r.message);
  BOOST_TEST(
      r.message.find("it exited with code 0 before its response; stderr: misbehave: group ") !=
          std::string::npos,
      r.message);
  const std::size_t at = r.message.find("group ");
  const pid_t group = at == std::string::npos ? 0 : std::atoi(r.message.c_str() + at + 6);
  BOOST_TEST_REQUIRE(group > 1, r.message);
  // By /proc, not kill(-group, 0): a killed child whose reaper (here init) has not yet reaped it
  // is a zombie, which kill still finds.
  BOOST_TEST(still_living(seconds, group).empty(), joined(living(seconds, group)));
}

// Nothing a candidate started outlives arcverify: `solve` (the hello, then the case) and a
// sweep's workers (a restart on each of the 4 cases with n = 4) each leave no `sleep` behind,
// and the sweep's messages say what the candidate did.
BOOST_AUTO_TEST_CASE(nothing_a_candidate_started_outlives_arcverify) {
  const std::string solve_seconds = unique_seconds(2);
  const auto solved = run_arcverify(
      "solve --n 4 --tf 5 --phi 1 --c 1 --method closed_form "
      "--candidate 'bad=python3 " +
      misbehave + " orphan=" + solve_seconds + "'");
  BOOST_TEST(solved.out.find("it exited with code 0 before its response") != std::string::npos,
             solved.out << solved.err);
  BOOST_TEST(still_living(solve_seconds).empty(), joined(living(solve_seconds)));

  const std::string run_seconds = unique_seconds(3);
  TempDir t;
  const auto r =
      run_arcverify("run -q --grid " + grid_file(t, grid_with_bad("orphan=" + run_seconds)) +
                    " --out " + t.path + "/run");
  BOOST_TEST(r.exit_code == 1, r.err);
  const auto results = results_of(t.path + "/run", "bad");
  BOOST_TEST_REQUIRE(results.size() == 12u);
  for (const auto& [id, j] : results) {
    if (id.rfind("n4_", 0) != 0) continue;
    BOOST_TEST(j["status"] == "crashed", id);
    BOOST_TEST(j["message"].get<std::string>().find("it exited with code 0 before its response") !=
                   std::string::npos,
               id << ": " << j["message"]);
  }
  BOOST_TEST(still_living(run_seconds).empty(), joined(living(run_seconds)));
}

// A candidate starts in its cwd, with its env set over the inherited environment: a variable
// set in both is there once, with the grid's value. The candidate reads its environment as exec
// gave it (/proc/self/environ; Debian's python3 by its path, since a wrapper script such as a
// pyenv shim would tidy the environment on its way) and then runs the Python example by a path
// relative to its directory; with the variable's value wrong, or without the cwd, it fails its
// hello.
BOOST_AUTO_TEST_CASE(a_candidate_runs_in_its_cwd_with_its_env) {
  const std::string dir = source + "/examples/candidates";
  const auto candidate = [&](const std::string& value, const std::string& cwd) {
    return std::string("[candidates.here]\ncommand = [\"/usr/bin/python3\", \"-c\", ") +
           R"('import runpy; e = open("/proc/self/environ", "rb").read().split(bytes(1)); )"
           R"(assert [x for x in e if x.startswith(b"ARCVERIFY_PROBE=")] == )"
           R"([b"ARCVERIFY_PROBE=yes"]; runpy.run_path("closed_form_raw.py", run_name="__main__")'])" +
           "\nenv = { ARCVERIFY_PROBE = \"" + value + "\" }\n" +
           (cwd.empty() ? "" : "cwd = \"" + cwd + "\"\n");
  };
  setenv("ARCVERIFY_PROBE", "inherited", 1);
  for (const auto& [value, cwd, code] :
       {std::tuple{std::string("yes"), dir, 0}, std::tuple{std::string("no"), dir, 2},
        std::tuple{std::string("yes"), std::string(), 2}}) {
    TempDir t;
    const auto r = run_arcverify("run -q --grid " + grid_file(t, candidate(value, cwd)) +
                                 " --out " + t.path + "/run");
    BOOST_TEST(r.exit_code == code, value << " " << cwd << ": " << r.out << r.err);
    if (code == 0) {
      BOOST_TEST(r.out.find("candidate here: PASS: 12 results") != std::string::npos, r.out);
    } else {
      BOOST_TEST(
          r.err.find("candidate 'here' (/usr/bin/python3) failed its hello") != std::string::npos,
          r.err);
    }
  }
  unsetenv("ARCVERIFY_PROBE");
}

// claim_rel = 1e-12: a claim 1e-11 off is a `claim` flag on each of the 4 cases, 1e-13 off none.
BOOST_AUTO_TEST_CASE(a_claim_is_judged_at_its_tolerance) {
  BOOST_TEST(check_tol::claim_rel == 1e-12);
  for (const auto& [mode, flags] :
       {std::pair{std::string("claim=1e-11"), 4}, std::pair{std::string("claim=1e-13"), 0}}) {
    TempDir t;
    const auto r = run_arcverify("run -q --grid " + grid_file(t, grid_with_bad(mode)) + " --out " +
                                 t.path + "/run");
    BOOST_TEST(r.exit_code == (flags ? 1 : 0), mode << ": " << r.out << r.err);
    const auto kinds = new_flags_by_kind(t.path + "/run", "bad");
    BOOST_TEST((kinds.count("claim") ? kinds.at("claim") : 0) == flags,
               mode << ": " << text_of(kinds));
    // Nothing else: the coefficients are right.
    BOOST_TEST(kinds.size() == (flags ? 1u : 0u), mode << ": " << text_of(kinds));
  }
}

// Markup, quotes, gnuplot's system(), | and a newline in its hello and its messages: every
// output stays well-formed, shows them as text, and nothing runs.
BOOST_AUTO_TEST_CASE(what_a_candidate_says_stays_text_in_every_output) {
  TempDir t;
  std::remove("/tmp/arcverify-pwned");
  const auto r = run_arcverify("run -q --grid " + grid_file(t, grid_with_bad("hostile")) +
                               " --out " + t.path + "/run");
  BOOST_TEST(r.exit_code == 1, r.err);
  BOOST_TEST(!fs::exists("/tmp/arcverify-pwned"), "a candidate's text reached a shell");
  const std::string dir = t.path + "/run";
  for (const char* xml : {"report.html", "junit.xml"}) {
    BOOST_TEST(std::system(("xmllint --noout " + dir + "/" + xml).c_str()) == 0, xml);
    const std::string text = slurp(dir + "/" + xml);
    BOOST_TEST(text.find("<script>") == std::string::npos, xml);
    BOOST_TEST(text.find("&lt;script&gt;") != std::string::npos, xml);
  }
  // Markdown: every table row has as many unescaped | as its header.
  std::istringstream md(slurp(dir + "/report.md"));
  std::size_t bars = 0;
  for (std::string line; std::getline(md, line);) {
    if (line.rfind("| ", 0) != 0) {
      bars = 0;
      continue;
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
      count += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    if (bars == 0) bars = count;
    BOOST_TEST(count == bars, "a Markdown row broken by a candidate's text: " << line);
  }
  // CSV: every record has the header's number of fields (Python's csv reader is the judge).
  const std::string check = "python3 -c \"import csv,sys; rows=list(csv.reader(open('" + dir +
                            "/results.csv'))); sys.exit(0 if all(len(r)==len(rows[0]) for r in "
                            "rows) and len(rows)==1+12*3 else 1)\"";
  BOOST_TEST(std::system(check.c_str()) == 0, "results.csv");
  const json manifest = json::parse(slurp(dir + "/manifest.json"));
  BOOST_TEST(manifest["candidates"][0]["hello"]["name"].get<std::string>().find('\n') ==
             std::string::npos);  // control characters became spaces
  BOOST_TEST(json::parse(slurp(dir + "/summary.json")).is_object());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(input)

BOOST_AUTO_TEST_CASE(commands_split_like_a_shell_without_one) {
  BOOST_TEST(split_command("python3 impl.py") == (std::vector<std::string>{"python3", "impl.py"}));
  BOOST_TEST(split_command("  a  'b c'  \"d \\\"e\\\"\" f\\ g ") ==
             (std::vector<std::string>{"a", "b c", "d \"e\"", "f g"}));
  BOOST_TEST(split_command("x;y $(z) `w`") ==
             (std::vector<std::string>{"x;y", "$(z)", "`w`"}));  // no shell: nothing expands
  BOOST_CHECK_THROW(split_command("a 'b"), InvalidInput);
  BOOST_CHECK_THROW(split_command("   "), InvalidInput);
}

BOOST_AUTO_TEST_CASE(names_are_checked_at_their_boundary) {
  BOOST_CHECK_NO_THROW(check_candidate_name(std::string(64, 'a')));
  BOOST_CHECK_THROW(check_candidate_name(std::string(65, 'a')), InvalidInput);
  BOOST_CHECK_NO_THROW(check_candidate_name("my_impl-2.0"));
  for (const char* bad : {"", "a b", "a/b", "<x>", "a|b", "a\"b"})
    BOOST_CHECK_THROW(check_candidate_name(bad), InvalidInput);
}

BOOST_AUTO_TEST_CASE(bad_candidate_input_is_refused_with_exit_2_and_nothing_written) {
  TempDir t;
  const std::string out = " --out " + t.path + "/run";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run -q --grid " + grid_file(t) + out + " --candidate python3", "must be NAME=COMMAND"},
      {"run -q --grid " + grid_file(t) + out + " --candidate 'a b=python3 x'",
       "candidate name 'a b'"},
      {"run -q --grid " + grid_file(t) + out + " --candidate \"x=python3 'open\"",
       "unterminated ' quote"},
      {"run -q --grid " + grid_file(t) + out + " --candidate x=/nonexistent/impl",
       "failed its hello: cannot start '/nonexistent/impl': No such file or directory"},
      {"run -q --grid " + grid_file(t) + out + " --candidate certified=python3",
       "the name of a built-in method"},
      {"run -q --grid " + grid_file(t, "[candidates.x]\ncommand = []\n", "empty.toml") + out,
       "candidates.x.command: must be a non-empty list"},
      {"run -q --grid " +
           grid_file(t, "[candidates.x]\ncommand = [\"a\"]\ntimeout = 1\n", "key.toml") + out,
       "candidates.x.timeout: unknown key; allowed: command, case_timeout_s, hello_timeout_s, env, "
       "cwd"},
      {"solve --n 4 --tf 1 --phi 1 --c 1 --candidate x=/nonexistent/impl", "failed its hello"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_arcverify(args);
    BOOST_TEST(r.exit_code == 2, args << ": " << r.err);
    BOOST_TEST(r.err.find(message) != std::string::npos, args << ": " << r.err);
    BOOST_TEST(r.out.empty(), args);
    BOOST_TEST(!fs::exists(t.path + "/run"), args);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(excerpts)

// What a message quotes of a candidate's output must be valid UTF-8 that nlohmann's dump takes
// (fuzz_candidate found E0 8C A0, an overlong form, passing as a character): each invalid form
// of the Unicode standard's table 3-7 becomes '?', valid characters stay, and nothing is cut
// inside a character.
BOOST_AUTO_TEST_CASE(a_quoted_excerpt_is_always_valid_utf8) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"caf\xc3\xa9", "caf\xc3\xa9"},            // é
      {"\xe2\x82\xac", "\xe2\x82\xac"},          // €
      {"\xf0\x9f\x98\x80", "\xf0\x9f\x98\x80"},  // U+1F600
      {"\xe0\x8c\xa0", "???"},                   // overlong 3-byte form
      {"\xc0\xaf", "??"},                        // overlong 2-byte form
      {"\xed\xa0\x80", "???"},                   // a surrogate
      {"\xf4\x90\x80\x80", "????"},              // past U+10FFFF
      {"\xf8\x88\x80\x80\x80", "?????"},         // no such lead byte
      {"a\nb\x01", "a b "},                      // control characters
      {"\xc3", "?"},                             // cut short
  };
  for (const auto& [in, want] : cases) {
    const std::string out = quoted_excerpt(in);
    BOOST_TEST(out == want);
    BOOST_CHECK_NO_THROW((void)json(out).dump());
  }
  // Cut at 3 characters, not 3 bytes: three é and the mark.
  BOOST_TEST(quoted_excerpt("\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9", 3) == "\xc3\xa9\xc3\xa9\xc3\xa9…");
}

BOOST_AUTO_TEST_SUITE_END()

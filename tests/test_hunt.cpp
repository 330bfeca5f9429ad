// The hunt (docs/design.md §4.10): it finds what a grid misses, bounded by evaluations (so the
// same on every machine): a narrow bump between the default grid's points (for 9 seeds of 10 or
// more), a fault in one corner of the box, one within 1e-6 of one n's switch; no false alarm on a
// correct candidate and closed_form; the shrunk case reproduces with `solve --check`; a killed hunt
// resumed ends as an uninterrupted one, and a resume of another hunt is refused; one worker or two
// judge the same cases. The badness is tested at its boundary against certified. Recorded with
// --history, hunts are runs of one series: the registry makes a finding known, a finding the
// previous night had is not one that appeared, a resume records once, the site shows the
// findings, a hunt is never a report's baseline, and a store path that cannot be one is refused.
#define BOOST_TEST_MODULE hunt
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "arcverify/history/history_store.hpp"
#include "arcverify/hunt/badness.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "test_support.hpp"

using namespace arcverify;
using namespace arcverify::test;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string source = ARCVERIFY_SOURCE_DIR;
const std::string planted = "python3 " + source + "/tests/candidates/planted_fault.py";
// Of the phases: what each hunt below may judge (the shrinking comes on top).
constexpr int evaluations = 300;

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// `arcverify hunt` of the default box for the candidate `p` (and closed_form when asked).
Run hunt(const std::string& out, const std::string& fault, int seed,
         const std::string& methods = "certified") {
  return run_arcverify("hunt -q --methods " + methods + " --candidate 'p=" + planted + " " + fault +
                       "' --evaluations " + std::to_string(evaluations) + " --seed " +
                       std::to_string(seed) + " --out " + out);
}

// The candidate's findings in DIR/hunt.json.
json findings(const std::string& out) {
  const json doc = read_json(out + "/hunt.json");  // kept: the loop reads into it
  for (const auto& m : doc.at("methods")) {
    if (m.at("method") == "p") return m.at("findings");
  }
  return json::array();
}

// Where the bump earns its flag: n = 5, within 0.05 of ln 193 (planted_fault.py).
bool on_the_bump(const json& c) {
  return c.at("n") == 5 && std::abs(std::log(c.at("kappa").get<double>() / 193.0)) < 0.05;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_narrow_bump_the_default_grid_misses_is_found_for_nine_seeds_of_ten) {
  TempDir dir;
  // The default grid samples the same box with 2160 cases, more than a hunt's evaluations: no flag.
  const auto grid = run_arcverify("run -q --methods certified --candidate 'p=" + planted +
                                  " bump' --out " + dir.path + "/grid");
  BOOST_TEST(grid.exit_code == 0, "the grid found the bump: " << grid.err);
  int found = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string out = dir.path + "/hunt-" + std::to_string(seed);
    const auto r = hunt(out, "bump", seed);
    BOOST_TEST_REQUIRE((r.exit_code == 0 || r.exit_code == 1), r.err);
    bool hit = false;
    for (const auto& f : findings(out)) hit = hit || on_the_bump(f.at("case"));
    BOOST_TEST_MESSAGE("seed " << seed << (hit ? ": found" : ": missed"));
    found += hit ? 1 : 0;
    BOOST_TEST((r.exit_code == 1) == hit, "seed " << seed << ": exit " << r.exit_code);
  }
  BOOST_TEST(found >= 9, found << " of 10 seeds found the bump");
}

BOOST_AUTO_TEST_CASE(the_shrunk_bump_reproduces_with_solve_check) {
  TempDir dir;
  BOOST_TEST_REQUIRE(hunt(dir.path + "/h", "bump", 1).exit_code == 1);
  const json f = findings(dir.path + "/h").at(0);
  const json shrunk = f.at("shrunk").at("case");
  BOOST_TEST(on_the_bump(shrunk), shrunk.dump());
  const double kappa = shrunk.at("kappa").get<double>();
  char two_digits[32];
  std::snprintf(two_digits, sizeof two_digits, "%.2g", kappa);
  BOOST_TEST(std::stod(two_digits) == kappa, "kappa " << kappa << " has more than 2 digits");
  const std::string command = f.at("reproduce").get<std::string>();
  const auto out = dir.path + "/reproduce.txt";
  const int status = std::system(("cd / && " + command + " > " + out + " 2>&1").c_str());
  BOOST_TEST(WEXITSTATUS(status) == 1, command);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(text.find("FLAG p " + f.at("kind").get<std::string>()) != std::string::npos, text);
}

BOOST_AUTO_TEST_CASE(a_fault_in_one_corner_is_found) {
  TempDir dir;
  BOOST_TEST(hunt(dir.path + "/h", "corner", 1).exit_code == 1);
  const json f = findings(dir.path + "/h");
  BOOST_TEST_REQUIRE(f.size() == 1u, f.dump());
  BOOST_TEST(f.at(0).at("kind") == "status");
  BOOST_TEST(f.at(0).at("shrunk").at("case").at("n") == 12);
}

BOOST_AUTO_TEST_CASE(a_fault_within_1e_6_of_one_switch_is_found) {
  TempDir dir;
  BOOST_TEST(hunt(dir.path + "/h", "switch", 1).exit_code == 1);
  const json f = findings(dir.path + "/h");
  BOOST_TEST_REQUIRE(f.size() >= 1u, f.dump());
  const json c = f.at(0).at("shrunk").at("case");
  const double s = std::pow(6.0 * std::pow(6.0 / 5.0, 5), 2);  // switch_kappa(7), by hand
  BOOST_TEST(c.at("n") == 7);
  BOOST_TEST(std::abs(c.at("kappa").get<double>() / s - 1.0) <= 1e-6, c.dump());
}

BOOST_AUTO_TEST_CASE(no_false_alarm_on_a_correct_candidate_and_closed_form) {
  TempDir dir;
  const auto r = run_arcverify("hunt -q --methods certified,closed_form --candidate 'ok=python3 " +
                               source + "/examples/candidates/closed_form_raw.py' --evaluations " +
                               std::to_string(evaluations) + " --out " + dir.path + "/h");
  BOOST_TEST(r.exit_code == 0, r.err);
  const json doc = read_json(dir.path + "/h/hunt.json");
  for (const auto& m : doc.at("methods")) {
    BOOST_TEST(m.at("findings").empty(), m.dump());
    BOOST_TEST(m.at("best_badness").get<double>() <= 0.0);
  }
}

BOOST_AUTO_TEST_CASE(killed_and_resumed_it_ends_as_an_uninterrupted_hunt) {
  TempDir dir;
  const std::string whole = dir.path + "/whole", cut = dir.path + "/cut";
  BOOST_TEST_REQUIRE(hunt(whole, "bump", 3).exit_code == 1);
  // Killed (-9) once 120 evaluations are on disk: counted in lines, not in seconds.
  const std::string args = "hunt -q --methods certified --candidate 'p=" + planted +
                           " bump' --evaluations " + std::to_string(evaluations) +
                           " --seed 3 --out " + cut;
  const std::string script =
      write_file(dir.path, "kill.sh",
                 std::string(ARCVERIFY_EXE) + " " + args + " & p=$!\nwhile [ \"$(cat " + cut +
                     "/evaluations.jsonl 2>/dev/null | wc -l)\" -lt 120 ]; do sleep 0.02; done\n" +
                     "kill -9 $p\nwait $p\n");
  BOOST_TEST_REQUIRE(std::system(("sh " + script + " 2>/dev/null").c_str()) != -1);
  BOOST_TEST_REQUIRE(!fs::exists(cut + "/hunt.json"), "the hunt ended before it was killed");
  const auto resumed = run_arcverify(args + " --resume");
  BOOST_TEST(resumed.exit_code == 1, resumed.err);
  BOOST_TEST(findings(cut) == findings(whole));
  std::ifstream a(whole + "/evaluations.jsonl"), b(cut + "/evaluations.jsonl");
  const std::string ta((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string tb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  BOOST_TEST((ta == tb), "the resumed hunt evaluated other cases");
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_with_nothing_written) {
  TempDir dir;
  for (const char* bad : {"--evaluations 0", "--budget-s -1", "--jobs 0", "--methods certified"}) {
    const auto r = run_arcverify(std::string("hunt -q ") + bad + " --out " + dir.path + "/h");
    BOOST_TEST(r.exit_code == 2, bad << ": " << r.err);
    BOOST_TEST(!fs::exists(dir.path + "/h"), bad);
  }
}

// badness > 0 exactly when the row earns a flag: lambda2 off by 2x the closed form's tolerance
// fires (badness log10(2)), 0.5x does not (log10(0.5)), against certified's own result.
BOOST_AUTO_TEST_CASE(badness_is_positive_exactly_past_the_tolerance) {
  const Problem p{6, 2.0, 3.0, 1.0};
  const MethodResult ref = run_method(*find_method(reference_method()), p, {});
  const double tol = effective_tolerance("closed_form", {}).s_max_rel;
  for (const double factor : {2.0, 0.5}) {
    MethodResult r = run_method(*find_method("closed_form"), p, {});
    r.lambda2 = ref.lambda2 * (1.0 + factor * tol);
    r.lambda1 = ref.lambda1;
    r.s_max = ref.s_max;
    r.max_accel_ratio = 1.0;
    const auto v = judge_case(p, {ref, r}, {}, {}).at(0);
    BOOST_TEST(v.badness == std::log10(factor), boost::test_tools::tolerance(1e-3));
    BOOST_TEST((v.kind == "lambda2_error") == (factor > 1.0), factor << ": " << v.kind);
  }
}

// The same seed and evaluations judge the same cases with the same verdicts whether the batches
// run in process or in the sweep's worker pool.
BOOST_AUTO_TEST_CASE(one_worker_or_two_the_same_hunt) {
  TempDir dir;
  std::string text[2];
  for (int jobs = 1; jobs <= 2; ++jobs) {
    const std::string out = dir.path + "/j" + std::to_string(jobs);
    const auto r = run_arcverify("hunt -q --methods closed_form --evaluations 120 --jobs " +
                                 std::to_string(jobs) + " --out " + out);
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
    std::ifstream in(out + "/evaluations.jsonl");
    text[jobs - 1].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  BOOST_TEST(std::count(text[0].begin(), text[0].end(), '\n') >= 121);
  BOOST_TEST((text[0] == text[1]), "--jobs 2 judged other cases or other verdicts");
}

// --resume continues only the hunt the file holds: another seed is refused, the file untouched.
BOOST_AUTO_TEST_CASE(resume_of_another_hunt_is_refused) {
  TempDir dir;
  const std::string out = dir.path + "/h", args = "hunt -q --methods closed_form --evaluations 20";
  BOOST_TEST_REQUIRE(run_arcverify(args + " --seed 1 --out " + out).exit_code == 0);
  fs::remove(out + "/hunt.json");
  std::ifstream before(out + "/evaluations.jsonl");
  const std::string text((std::istreambuf_iterator<char>(before)),
                         std::istreambuf_iterator<char>());
  const auto r = run_arcverify(args + " --seed 2 --out " + out + " --resume");
  BOOST_TEST(r.exit_code == 2, r.err);
  BOOST_TEST(r.err.find("another hunt's") != std::string::npos, r.err);
  std::ifstream after(out + "/evaluations.jsonl");
  BOOST_TEST((text == std::string((std::istreambuf_iterator<char>(after)),
                                  std::istreambuf_iterator<char>())));
}

namespace {

// The corner fault is at one of the box's 16 corners, judged first: 120 evaluations find it.
constexpr int recorded_evaluations = 120;

// A hunt of the corner fault recorded into the store DB.
Run hunt_into(const std::string& db, const std::string& out, int seed,
              const std::string& extra = "") {
  return run_arcverify("hunt -q --methods certified --candidate 'p=" + planted +
                       " corner' --evaluations " + std::to_string(recorded_evaluations) +
                       " --seed " + std::to_string(seed) + " --history " + db + " --out " + out +
                       extra);
}

// As the site's pages escape text (reports' escape_xml).
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '"')
      out += "&quot;";
    else
      out += ch;
  }
  return out;
}

const history::MethodFigures& figures_of(const history::RunDetail& d, const std::string& m) {
  for (const auto& f : d.methods)
    if (f.method == m) return f;
  BOOST_FAIL("no figures of " << m << " in run " << d.run.id);
  return d.methods.front();
}

}  // namespace

// Three nights of one hunt (seeds 1, 2, 3) into one store: one series; each night's finding is
// new by the registry until an entry names it (night 3), and night 2's is not one that appeared
// against night 1 (history compare); the best badness is the status verdict's.
BOOST_AUTO_TEST_CASE(
    hunts_recorded_in_a_store_are_one_series_and_the_registry_makes_findings_known) {
  TempDir dir;
  const std::string db = dir.path + "/h.sqlite";
  BOOST_TEST_REQUIRE(hunt_into(db, dir.path + "/n1", 1).exit_code == 1);
  BOOST_TEST_REQUIRE(hunt_into(db, dir.path + "/n2", 2).exit_code == 1);
  const std::string registry =
      write_file(dir.path, "known.toml",
                 "[[finding]]\nid = \"planted-corner\"\nmethod = \"p\"\nkind = \"status\"\n"
                 "reason = \"planted: the candidate fails in one corner\"\n");
  const auto third = hunt_into(db, dir.path + "/n3", 3, " --registry " + registry);
  BOOST_TEST_REQUIRE(third.exit_code == 0, third.err);
  history::HistoryStore store(db);
  const auto runs = store.runs();
  BOOST_TEST_REQUIRE(runs.size() == 3u);
  for (const auto& r : runs) {
    BOOST_TEST(r.grid_hash == runs[0].grid_hash);
    BOOST_TEST(r.grid_source == "hunt:built-in default");
  }
  BOOST_TEST(runs[0].grid_hash.rfind("hunt-", 0) == 0u, runs[0].grid_hash);
  const json night1 = read_json(dir.path + "/n1/hunt.json");
  const auto d1 = store.detail(runs[0].id), d3 = store.detail(runs[2].id);
  BOOST_TEST(*figures_of(d1, "p").best_badness == hunt_badness::verdict_badness);
  BOOST_TEST(*figures_of(d1, "p").evaluations ==
             night1.at("methods").at(0).at("evaluations").get<long long>());
  BOOST_TEST_REQUIRE(d1.flags.size() == 1u);
  BOOST_TEST(d1.flags[0].kind == "status");
  BOOST_TEST(d1.flags[0].finding.empty());
  BOOST_TEST((d1.run.new_flags == 1 && d3.run.new_flags == 0 && d3.run.known_flags == 1));
  BOOST_TEST_REQUIRE(d3.flags.size() == 1u);
  BOOST_TEST(d3.flags[0].finding == "planted-corner");
  const auto compared =
      run_arcverify("history compare --db " + db + " " + std::to_string(runs[0].id) + " " +
                    std::to_string(runs[1].id) + " --format json");
  BOOST_TEST(compared.exit_code == 0, compared.out << compared.err);
  BOOST_TEST(json::parse(compared.out).at("appeared").empty(), compared.out);
}

// The site of such a store: the series on the index, and each hunt's run page with its
// findings (kind, new or known, the previous night's, the reproduce command of hunt.json).
BOOST_AUTO_TEST_CASE(the_published_site_shows_a_hunts_findings_and_a_resume_records_once) {
  TempDir dir;
  const std::string db = dir.path + "/h.sqlite", site = dir.path + "/site";
  BOOST_TEST_REQUIRE(hunt_into(db, dir.path + "/n1", 1).exit_code == 1);
  BOOST_TEST_REQUIRE(hunt_into(db, dir.path + "/n2", 2).exit_code == 1);
  const auto again = hunt_into(db, dir.path + "/n2", 2, " --resume");
  BOOST_TEST(again.exit_code == 1, again.err);
  BOOST_TEST(again.out.find("already in " + db + " as run 2") != std::string::npos, again.out);
  const auto published = run_arcverify("history publish --db " + db + " --out " + site);
  BOOST_TEST_REQUIRE(published.exit_code == 0, published.out << published.err);
  const std::string hash = history::HistoryStore(db).runs().at(0).grid_hash;
  BOOST_TEST(history::HistoryStore(db).runs().size() == 2u);
  BOOST_TEST(slurp(site + "/index.html").find(hash) != std::string::npos);
  const std::string page = slurp(site + "/runs/2.html");
  const json finding = findings(dir.path + "/n2").at(0);
  BOOST_TEST(page.find("Hunt findings") != std::string::npos);
  BOOST_TEST(
      page.find(xml_escaped(finding.at("reproduce").get<std::string>())) != std::string::npos,
      finding.at("reproduce"));
  BOOST_TEST(page.find("<td>status</td><td>new</td><td>yes (run 1)</td>") != std::string::npos,
             page);
}

// --history that cannot be a store (a directory; a file in a directory that does not exist):
// exit 2 naming it, before the hunt, so neither --out nor the store is written.
BOOST_AUTO_TEST_CASE(a_history_that_cannot_be_a_store_is_refused_with_nothing_written) {
  TempDir dir;
  for (const std::string& bad : {dir.path, dir.path + "/no/such/h.sqlite"}) {
    const auto r = run_arcverify("hunt -q --methods closed_form --evaluations 5 --history " + bad +
                                 " --out " + dir.path + "/h");
    BOOST_TEST(r.exit_code == 2, bad << ": " << r.err);
    BOOST_TEST(r.err.find(bad) != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(dir.path + "/h"), bad);
    BOOST_TEST(!fs::exists(dir.path + "/no"), bad);
  }
}

// A hunt in the store is of its own series and never a report's baseline: `latest` passes over
// it to the newest sweep, and its id is refused by name.
BOOST_AUTO_TEST_CASE(a_hunt_is_never_a_reports_baseline) {
  TempDir dir;
  const std::string db = dir.path + "/h.sqlite", run = dir.path + "/run";
  const std::string grid = write_file(dir.path, "g.toml",
                                      "[grid]\nn = [4]\nkappa = [2.0]\ntf = [1.0]\nc = [1.0]\n"
                                      "[run]\nmethods = [\"closed_form\", \"certified\"]\n");
  BOOST_TEST_REQUIRE(
      run_arcverify("run -q --grid " + grid + " --history " + db + " --out " + run).exit_code == 0);
  BOOST_TEST_REQUIRE(run_arcverify("hunt -q --grid " + grid + " --evaluations 5 --history " + db +
                                   " --out " + dir.path + "/h")
                         .exit_code == 0);
  const auto latest =
      run_arcverify("report " + run + " --baseline-db " + db + " --baseline-run latest");
  BOOST_TEST(latest.exit_code == 0, latest.err);
  BOOST_TEST(read_json(run + "/summary.json").at("baseline").at("source") == db + " run 1");
  const auto hunt_run =
      run_arcverify("report " + run + " --baseline-db " + db + " --baseline-run 2");
  BOOST_TEST(hunt_run.exit_code == 2, hunt_run.err);
  BOOST_TEST(hunt_run.err.find("run 2 of " + db + " is a hunt") != std::string::npos, hunt_run.err);
}

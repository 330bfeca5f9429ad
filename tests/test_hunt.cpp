// The hunt (docs/design.md §4.10): it finds what a grid misses, bounded by evaluations (so the
// same on every machine): a narrow bump between the default grid's points (for 9 seeds of 10 or
// more), a fault in one corner of the box, one within 1e-6 of one n's switch; no false alarm on a
// correct candidate and closed_form; the shrunk case reproduces with `solve --check`; a killed hunt
// resumed ends as an uninterrupted one, and a resume of another hunt is refused; one worker or two
// judge the same cases. The badness is tested at its boundary against certified.
#define BOOST_TEST_MODULE hunt
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>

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

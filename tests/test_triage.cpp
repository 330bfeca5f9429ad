// solve --check, each flag's `reproduce` command and the triage along kappa (docs/design.md
// §4.6): a candidate planted to fail above kappa0 = 123.456 (t_f = 1, c = 1) must get its edge
// from the triage within 1e-6 relative, and a flag's command, run through a shell, must say the
// kind again and exit 1. The triage's time budgets act at their boundary, on a clock set by
// hand, and a group is said cut only where the budget refused one of its probes.
#define BOOST_TEST_MODULE triage
#include <filesystem>
#include <limits>
#include <sstream>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/reports/report.hpp"
#include "test_support.hpp"
#include "triage.hpp"

using namespace arcverify::test;
using json = nlohmann::json;

namespace {

const std::string source = ARCVERIFY_SOURCE_DIR;
const std::string planted_script = source + "/tests/candidates/scaled_above.py";
constexpr double kappa0 = 123.456;
// The triage's promise (reports/triage/triage.hpp, triage_limit::edge_rel).
constexpr double edge_rel = 1e-6;

// The planted candidate as --candidate takes it: `script` run by python3 with kappa0, 1.001.
std::string planted(const std::string& script = planted_script) {
  return "planted=python3 '" + script + "' 123.456 1.001";
}

std::string solve_planted(double phi, const std::string& extra = "") {
  return "solve --n 4 --tf 1 --c 1 --phi " + std::to_string(phi) + " --candidate \"" + planted() +
         "\" --method planted --check" + extra;
}

// `text` as one word of a POSIX shell (and of --candidate's splitting): in single quotes, each '
// as '\''.
std::string single_quoted(const std::string& text) {
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

// Every method by kind for `method` in a run's summary.json.
std::set<std::string> new_kinds(const json& summary, const std::string& method) {
  std::set<std::string> out;
  for (const auto& f : summary["flags"]) {
    if (f["method"] == method && !f["known"].get<bool>()) out.insert(f["kind"].get<std::string>());
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(solve_check)

BOOST_AUTO_TEST_CASE(a_clean_method_exits_0_and_the_planted_one_exits_1_just_past_kappa0) {
  const auto clean =
      run_arcverify("solve --n 4 --tf 1 --phi 200 --c 1 --method closed_form --check");
  BOOST_TEST(clean.exit_code == 0, clean.out << clean.err);
  BOOST_TEST(clean.out.find("0 new flags") != std::string::npos, clean.out);
  // Just inside kappa0 the planted candidate is the closed form: no flag.
  const auto inside = run_arcverify(solve_planted(123.455));
  BOOST_TEST(inside.exit_code == 0, inside.out << inside.err);
  BOOST_TEST(inside.out.find("FLAG") == std::string::npos, inside.out);
  // Just past, its coefficients are 1.001 times too large: every error is 1e-3.
  const auto past = run_arcverify(solve_planted(123.457));
  BOOST_TEST(past.exit_code == 1, past.out << past.err);
  for (const char* kind : {"s_max_error", "lambda1_error", "lambda2_error"}) {
    BOOST_TEST(past.out.find(std::string("FLAG planted ") + kind + ": size 1.000e-03") !=
                   std::string::npos,
               kind << "\n"
                    << past.out);
  }
  // |a| holds v^2/c, quadratic in the coefficients: 1.001^2 - 1.
  BOOST_TEST(past.out.find("FLAG planted infeasible: size 2.001e-03") != std::string::npos,
             past.out);
}

BOOST_AUTO_TEST_CASE(tolerance_overrides_judge_at_their_boundary) {
  // The planted s_max and lambda errors are 1e-3, its violation 2.001e-3 (up to rounding): a
  // tolerance of 1.01e-3 passes the first, 0.99e-3 does not; 2.01e-3 passes the violation.
  const std::string wide =
      " --tolerance planted.s_max_rel=1.01e-3 --tolerance planted.feasibility=2.01e-3";
  const std::string narrow =
      " --tolerance planted.s_max_rel=0.99e-3 --tolerance planted.feasibility=2.01e-3";
  const auto passes = run_arcverify(solve_planted(200, wide));
  BOOST_TEST(passes.exit_code == 0, passes.out << passes.err);
  const auto fails = run_arcverify(solve_planted(200, narrow));
  BOOST_TEST(fails.exit_code == 1, fails.out << fails.err);
  BOOST_TEST(fails.out.find("FLAG planted s_max_error") != std::string::npos, fails.out);
  BOOST_TEST(fails.out.find("FLAG planted infeasible") == std::string::npos, fails.out);
  const auto bad = run_arcverify(solve_planted(200, " --tolerance planted.speed=1"));
  BOOST_TEST(bad.exit_code == 2, bad.out << bad.err);
  BOOST_TEST(bad.err.find("speed") != std::string::npos, bad.err);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(triage)

// The script at a path full of what a shell would expand or split: the `reproduce` command
// must keep it one word.
BOOST_AUTO_TEST_CASE(the_planted_edge_is_found_and_a_flags_command_reproduces_it) {
  TempDir t;
  const std::string odd_dir = t.path + "/a dir $HOME `id` it's \"q\"";
  std::filesystem::create_directories(odd_dir);
  const std::string script = odd_dir + "/scaled.py";
  std::filesystem::copy_file(planted_script, script);
  // Quoted twice: for --candidate's own word splitting, then for the test's shell.
  const std::string quoted =
      single_quoted("planted=python3 " + single_quoted(script) + " 123.456 1.001");
  const std::string grid = write_file(t.path, "grid.toml",
                                      "[grid]\nn = [4]\ntf = [1.0]\nc = [1.0]\n"
                                      "kappa = { linspace = [100.0, 150.0, 6] }\n"
                                      "[run]\nmethods = [\"certified\"]\n");
  const auto run = run_arcverify("run -q --jobs 1 --grid '" + grid + "' --out " + t.path +
                                 "/run --candidate " + quoted);
  BOOST_TEST_REQUIRE(run.exit_code == 1, run.out << run.err);
  const json summary = json::parse(slurp(t.path + "/run/summary.json"));
  const std::set<std::string> kinds = new_kinds(summary, "planted");
  BOOST_TEST(kinds.count("s_max_error") == 1u);
  std::size_t groups = 0;
  for (const auto& g : summary["triage"]) {
    if (g["method"] != "planted") continue;
    ++groups;
    BOOST_TEST(g["n"] == 4);
    BOOST_TEST_REQUIRE(g["edges"].size() == 1u, g.dump());
    const double edge = g["edges"][0].get<double>();
    BOOST_TEST(std::abs(edge / kappa0 - 1) <= edge_rel, g.dump());
    BOOST_TEST(g["note"] == "", g.dump());
    BOOST_TEST(g["solves"].get<int>() <= 40, g.dump());
  }
  BOOST_TEST(groups == kinds.size(), summary["triage"].dump());
  // One flag's command, through a shell, with this build's arcverify first on PATH.
  std::string command;
  for (const auto& f : summary["flags"]) {
    if (f["method"] == "planted" && f["kind"] == "s_max_error") command = f["reproduce"];
  }
  BOOST_TEST_REQUIRE(!command.empty());
  BOOST_TEST(command.find("--check") != std::string::npos, command);
  const std::string bin = std::filesystem::path(ARCVERIFY_EXE).parent_path().string();
  const std::string sh =
      write_file(t.path, "reproduce.sh", "PATH='" + bin + "':$PATH\n" + command + "\n");
  const auto again = run_program("/bin/sh", "'" + sh + "'");
  BOOST_TEST(again.exit_code == 1, command << "\n" << again.out << again.err);
  BOOST_TEST(again.out.find("FLAG planted s_max_error") != std::string::npos, again.out);
  // The same command in results.csv's last column and the report's Triage table.
  const std::string csv = slurp(t.path + "/run/results.csv");
  BOOST_TEST(csv.substr(0, csv.find('\n')).find(",reproduce") != std::string::npos);
  const std::string md = slurp(t.path + "/run/report.md");
  BOOST_TEST(md.find("## Triage") != std::string::npos);
  BOOST_TEST(md.find("123.456") != std::string::npos, md);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(triage_budget)

namespace reports = arcverify::reports;

namespace {

// closed_form and its reference at kappa = 100 and 150 (n = 4, t_f = 1, c = 1), closed_form's
// distance at 150 raised 1 %: one group of new flags with one edge. Its probes re-run the real
// closed_form, which is right, so the bisection walks onto 150.
arcverify::Comparison one_planted_edge() {
  std::vector<arcverify::ResultRow> rows;
  for (const double kappa : {100.0, 150.0}) {
    const arcverify::Problem p{.n = 4, .tf = 1.0, .phi = kappa, .c = 1.0};
    for (const char* m : {"certified", "closed_form"}) {
      arcverify::MethodResult r = arcverify::run_method(*arcverify::find_method(m), p, {});
      if (kappa == 150.0 && r.method == "closed_form") r.s_max *= 1.01;
      rows.push_back({arcverify::case_id(p), p, r});
    }
  }
  return arcverify::compare(rows, {}, arcverify::load_registry(reports::default_registry_path()));
}

// A clock that stands still and then, from its call number `past_from` on, stands past any
// budget. The triage of one group with one edge calls it: once for its start, once as the group
// starts and once before the edge (may a probe start?), three times a probe (may it start?, and
// its time before and after), then twice after the last probe (did a budget cut the group?, and
// the triage's elapsed time): 5 + 3 solves in all.
struct ScriptedClock {
  long long calls = 0;
  long long past_from = std::numeric_limits<long long>::max();
  reports::ProbeClock::Now now() {
    return [this] { return calls++ >= past_from ? 1e9 : 0.0; };
  }
};

}  // namespace

// The budget running out just after the last probe started (its time is taken on the stopped
// clock) cuts nothing: the group keeps its edge, has no note, and the budget is not spent. Running
// out one call earlier, just before the last probe may start, refuses it: the group is cut, and
// the budget spent.
BOOST_AUTO_TEST_CASE(a_budget_that_runs_out_after_the_last_probe_cuts_nothing) {
  const arcverify::Comparison cmp = one_planted_edge();
  const reports::ReproduceContext context;
  const std::string registry = reports::default_registry_path();
  const auto triage = [&](ScriptedClock& script) {
    const reports::ProbeClock clock({}, script.now());
    return reports::run_triage(cmp, context, registry, clock);
  };
  ScriptedClock free_run;
  const reports::Triage whole = triage(free_run);
  BOOST_TEST_REQUIRE(whole.groups.size() == 1u);
  BOOST_TEST_REQUIRE(whole.groups[0].edges.size() == 1u, whole.groups[0].note);
  BOOST_TEST(whole.groups[0].edges[0] == 150.0, boost::test_tools::tolerance(edge_rel));
  BOOST_TEST(whole.groups[0].note == "");
  BOOST_TEST(!whole.budget_spent);
  const int solves = whole.groups[0].solves;
  BOOST_TEST_REQUIRE(solves > 2);
  BOOST_TEST_REQUIRE(free_run.calls == 5 + 3 * solves);  // the pattern ScriptedClock describes
  const long long last_may_start = free_run.calls - 5;

  ScriptedClock after_last{0, last_may_start + 1};
  const reports::Triage after = triage(after_last);
  BOOST_TEST(after.groups[0].solves == solves);
  BOOST_TEST(after.groups[0].edges == whole.groups[0].edges);
  BOOST_TEST(after.groups[0].note == "");
  BOOST_TEST(!after.budget_spent);

  ScriptedClock before_last{0, last_may_start};
  const reports::Triage before = triage(before_last);
  BOOST_TEST(before.groups[0].solves == solves - 1);
  std::ostringstream ran_out;
  ran_out << "cut: the triage's budget of " << reports::triage_limit::total_budget_s
          << " s ran out";
  BOOST_TEST(before.groups[0].note == ran_out.str());
  BOOST_TEST(before.budget_spent);
}

// No probe starts once the overall budget has passed; just inside it one does.
BOOST_AUTO_TEST_CASE(the_overall_budget_stops_probes_just_past_it) {
  double now = 100.0;
  const reports::ProbeClock clock({2.0, 10.0}, [&] { return now; });
  BOOST_TEST(clock.may_start());
  now = 100.0 + 10.0 * (1 - 1e-9);
  BOOST_TEST(clock.may_start());
  now = 100.0 + 10.0 * (1 + 1e-9);
  BOOST_TEST(!clock.may_start());
}

// A probe is timed by the clock; one just past the per-solve budget is past it, one of exactly
// the budget is not.
BOOST_AUTO_TEST_CASE(a_probe_just_past_the_per_solve_budget_is_past_it) {
  double now = 0.0;
  const reports::ProbeClock clock({2.0, 10.0}, [&] { return now; });
  for (const double took : {2.0, 2.0 * (1 + 1e-9)}) {
    const double seconds = clock.time([&] { now += took; });
    BOOST_TEST(seconds == took, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(clock.past_solve_budget(seconds) == (took > 2.0), took);
  }
  BOOST_TEST(reports::triage_limit::solve_budget_s < reports::triage_limit::total_budget_s);
}

// The run's report says its budgets, and the planted edge is found within them: no cut.
BOOST_AUTO_TEST_CASE(the_budgets_are_echoed_in_summary_json_and_the_report) {
  TempDir t;
  const std::string grid = write_file(t.path, "grid.toml",
                                      "[grid]\nn = [4]\ntf = [1.0]\nc = [1.0]\n"
                                      "kappa = [100.0, 150.0]\n"
                                      "[run]\nmethods = [\"certified\"]\n");
  const auto run = run_arcverify("run -q --jobs 1 --grid '" + grid + "' --out " + t.path +
                                 "/run --candidate \"" + planted() + "\"");
  BOOST_TEST_REQUIRE(run.exit_code == 1, run.out << run.err);
  const json summary = json::parse(slurp(t.path + "/run/summary.json"));
  const json& limits = summary["triage_limits"];
  BOOST_TEST(limits["solve_budget_s"] == reports::triage_limit::solve_budget_s);
  BOOST_TEST(limits["total_budget_s"] == reports::triage_limit::total_budget_s);
  BOOST_TEST(limits["budget_spent"] == false);
  for (const auto& g : summary["triage"]) BOOST_TEST(g["note"] == "", g.dump());
  const std::string md = slurp(t.path + "/run/report.md");
  std::ostringstream said;  // as {:g} prints it
  said << "no probe starts after " << reports::triage_limit::total_budget_s
       << " s of triage, and a probe past " << reports::triage_limit::solve_budget_s << " s";
  BOOST_TEST(md.find(said.str()) != std::string::npos, md);
}

BOOST_AUTO_TEST_SUITE_END()

// The run records, typed (docs/design.md §4.3): a run directory that arcverify 0.1.0 wrote before
// they were typed (tests/data/main_run) reads into Manifest and Summary, field for field as its
// JSON says, is written back byte for byte, and still reports; every part of both records
// round-trips writer -> reader -> writer; reading a manifest leaves the method catalogue as it
// was, and the run's candidates join it only by register_run_candidates.
#define BOOST_TEST_MODULE run_records
#include <cmath>
#include <filesystem>

#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/manifest.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/results/summary.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "test_support.hpp"

using namespace arcverify;
using namespace arcverify::test;

namespace {
const OptionValue& option_value_of(const Options& options, const std::string& key) {
  for (const auto& [k, v] : options) {
    if (k == key) return v;
  }
  throw std::logic_error("no option " + key);
}
}  // namespace

namespace {

const std::string main_run = std::string(ARCVERIFY_SOURCE_DIR) + "/tests/data/main_run";

// The file's JSON, read independently of the structs.
Json raw(const std::string& name) {
  return Json::parse(slurp(main_run + "/" + name));
}

// What the writers put in a file (atomic_file.hpp): two-space indentation, one newline.
std::string file_text(const Json& j) {
  return j.dump(2) + "\n";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(main_run_directory)

// First in this program: no other case has registered the fixture's candidate yet.
BOOST_AUTO_TEST_CASE(reading_its_manifest_leaves_the_catalogue_unchanged) {
  const std::size_t methods = all_methods().size();
  BOOST_TEST_REQUIRE(!is_candidate("closed_form_py"));
  const Manifest m = read_manifest(main_run + "/manifest.json");
  BOOST_TEST_REQUIRE(m.candidates.size() == 1u);
  BOOST_TEST(!is_candidate("closed_form_py"));
  BOOST_TEST(!find_method("closed_form_py"));
  BOOST_TEST(all_methods().size() == methods);
  // The named call is what adds them; a second time is a no-op.
  register_run_candidates(m, main_run);
  BOOST_TEST(is_candidate("closed_form_py"));
  BOOST_TEST(all_methods().size() == methods + 1);
  register_run_candidates(m, main_run);
  BOOST_TEST(all_methods().size() == methods + 1);
  // The recorded grid expands to the recorded hash and cases, the candidate among its methods.
  const Grid grid = recorded_grid(m, main_run);
  BOOST_TEST(grid.hash == m.grid.hash);
  BOOST_TEST(static_cast<long long>(grid.cases.size()) == m.grid.cases);
  BOOST_TEST(grid.methods == m.methods);
  BOOST_TEST(grid.tolerances.count("nlopt_slsqp") == 1u);
}

BOOST_AUTO_TEST_CASE(its_manifest_reads_field_for_field) {
  const Json j = raw("manifest.json");
  const Manifest m = read_manifest(main_run + "/manifest.json");
  BOOST_TEST(m.tool == j["tool"].get<std::string>());
  BOOST_TEST_REQUIRE(m.versions.size() == j["versions"].size());
  BOOST_TEST(m.versions.front().first == "arcverify");
  BOOST_TEST(m.version("arcverify") == j["versions"]["arcverify"].get<std::string>());
  BOOST_TEST(m.version("git_revision") == "b32f1fd0338b");
  BOOST_TEST(m.version("no such library") == "?");
  BOOST_TEST(m.command == j["command"].get<std::string>());
  BOOST_TEST(m.grid.source == "tests/data/main_run/grid.toml");
  BOOST_TEST(m.grid.hash == j["grid"]["hash"].get<std::string>());
  BOOST_TEST(m.grid.cases == 2);
  BOOST_TEST(m.grid.text == slurp(main_run + "/grid.toml"));
  BOOST_TEST(m.methods == j["methods"].get<std::vector<std::string>>());
  BOOST_TEST(m.methods.back() == "closed_form_py");
  BOOST_TEST(recorded_options_json(m.options) == j["options"]);
  const Options* slsqp = recorded_for(m.overrides, "nlopt_slsqp");
  BOOST_TEST_REQUIRE((slsqp && slsqp->size() == 1u));
  BOOST_TEST(std::get<double>((*slsqp)[0].second) == 1e-10);
  BOOST_TEST(m.case_timeout_s == 30.0);
  BOOST_TEST(m.shard.k == 1);
  BOOST_TEST(m.shard.n == 1);
  BOOST_TEST(m.jobs == j["jobs"].get<int>());
  BOOST_TEST(m.host == j["host"].get<std::string>());
  BOOST_TEST(m.start == j["start"].get<std::string>());
  BOOST_TEST_REQUIRE(m.end.has_value());
  BOOST_TEST(*m.end == j["end"].get<std::string>());
  BOOST_TEST(m.complete);
  BOOST_TEST(m.resumed.empty());
  BOOST_TEST(m.candidates[0].name == j["candidates"][0]["name"].get<std::string>());
  BOOST_TEST(m.candidates[0].command ==
             j["candidates"][0]["command"].get<std::vector<std::string>>());
  BOOST_TEST(m.candidates[0].case_timeout_s == 10.0);
  BOOST_TEST(m.candidates[0].cwd == "examples/candidates");
  BOOST_TEST(m.candidates[0].protocol.value_or(0) == 1);
  BOOST_TEST_REQUIRE(m.candidates[0].hello.has_value());
  BOOST_TEST(m.candidates[0].hello->name == "closed_form.py");
  BOOST_TEST(m.candidates[0].hello->version == "1.0");
  BOOST_TEST(!m.candidates[0].hello_timeout_s.has_value());
  BOOST_TEST_REQUIRE(m.results.has_value());
  BOOST_TEST(m.results->lines == 10);
  BOOST_TEST(m.results->expected == 10);
  BOOST_TEST(!m.merged_from.has_value());
}

BOOST_AUTO_TEST_CASE(its_summary_reads_field_for_field) {
  const Json j = raw("summary.json");
  const Summary s = read_summary(main_run + "/summary.json");
  BOOST_TEST(s.verdict == "FAIL: 5 new flags (4 known)");
  BOOST_TEST(s.new_flags == 5);
  BOOST_TEST(s.known_flags == 4);
  BOOST_TEST(s.results == 10);
  BOOST_TEST_REQUIRE(s.methods.size() == 5u);
  BOOST_TEST(s.methods[1].first == "paper_printed");  // the report's order, not alphabetical
  const auto& slsqp = s.methods[3];
  BOOST_TEST(slsqp.first == "nlopt_slsqp");
  BOOST_TEST(slsqp.second.results == 2);
  BOOST_TEST(slsqp.second.new_flags == j["methods"]["nlopt_slsqp"]["new_flags"].get<long long>());
  BOOST_TEST(slsqp.second.tolerance_s_max == 1e-17);
  BOOST_TEST(slsqp.second.worst_error == j["methods"]["nlopt_slsqp"]["worst_error"].get<double>());
  BOOST_TEST(s.methods[2].second.proved == 2);  // certified: both intervals proved
  BOOST_TEST_REQUIRE(s.flags.size() == 9u);
  const Summary::Flag& erratum = s.flags[0];
  BOOST_TEST(erratum.method == "paper_printed");
  BOOST_TEST(erratum.kind == "erratum");
  BOOST_TEST(erratum.known);
  BOOST_TEST(erratum.finding == "erratum-second-term-sign");
  BOOST_TEST(erratum.problem.n == j["flags"][0]["case"]["n"].get<int>());
  const Summary::Flag& error = s.flags[2];
  BOOST_TEST(error.kind == "s_max_error");
  BOOST_TEST(!error.known);
  BOOST_TEST(error.finding.empty());
  BOOST_TEST(error.tolerance == 1e-17);
  BOOST_TEST(error.size == j["flags"][2]["size"].get<double>());
  BOOST_TEST(s.registry.size() == j["registry"].size());
  BOOST_TEST_REQUIRE(s.tolerances.methods.size() == j["tolerances"]["methods"].size());
  BOOST_TEST(s.tolerances.methods[3].first == "nlopt_slsqp");
  BOOST_TEST(s.tolerances.methods[3].second.s_max_rel == 1e-17);  // the grid's override
  BOOST_TEST_REQUIRE(s.tolerances.constants.size() == 3u);        // 0.1.0 wrote three
  BOOST_TEST(s.tolerances.constants[0].first == "end_velocity_rel");
  BOOST_TEST(s.tolerances.constants[0].second == j["tolerances"]["end_velocity_rel"].get<double>());
  BOOST_TEST(!s.tolerances.checks.has_value());  // and no checks
  BOOST_TEST(s.manifest.grid.hash == j["manifest"]["grid"]["hash"].get<std::string>());
  BOOST_TEST(!s.baseline.has_value());
  BOOST_TEST_REQUIRE(s.plots.has_value());
  BOOST_TEST(s.plots->written == j["plots"]["written"].get<long long>());
}

BOOST_AUTO_TEST_CASE(the_writers_give_back_its_bytes) {
  BOOST_TEST(file_text(manifest_json(read_manifest(main_run + "/manifest.json"))) ==
             slurp(main_run + "/manifest.json"));
  BOOST_TEST(file_text(summary_json(read_summary(main_run + "/summary.json"))) ==
             slurp(main_run + "/summary.json"));
}

// `report` on it: exit 1 (the new flags of the tolerance too tight to pass), the same verdict
// and flags as the report of 0.1.0, and a summary that reads.
BOOST_AUTO_TEST_CASE(it_still_reports) {
  TempDir t;
  const Run r = run_arcverify("report " + main_run + " --out " + t.path + "/report");
  BOOST_TEST(r.exit_code == 1, r.err);
  const Summary now = read_summary(t.path + "/report/summary.json");
  const Summary then = read_summary(main_run + "/summary.json");
  BOOST_TEST(now.verdict == then.verdict);
  BOOST_TEST(now.new_flags == then.new_flags);
  BOOST_TEST(now.known_flags == then.known_flags);
  BOOST_TEST_REQUIRE(now.flags.size() == then.flags.size());
  for (std::size_t i = 0; i < now.flags.size(); ++i) {
    BOOST_TEST(now.flags[i].kind == then.flags[i].kind);
    BOOST_TEST(now.flags[i].finding == then.flags[i].finding);
  }
  BOOST_TEST(manifest_json(now.manifest) == manifest_json(then.manifest));
  const std::string md = slurp(t.path + "/report/report.md");
  BOOST_TEST(md.find("candidate") != std::string::npos);
  BOOST_TEST(md.find("closed_form_py") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

// tests/data/baseline_run (its grid.toml says how it was made): a run and its report against a
// baseline as arcverify 0.2.0 wrote them before the baseline diff and the candidates were typed,
// with every part of summary.json an older reader kept as raw JSON (the baseline's flags and
// per-method changes, each flag's reproduce, the triage and its limits).
BOOST_AUTO_TEST_SUITE(baseline_run_directory)

const std::string baseline_run = std::string(ARCVERIFY_SOURCE_DIR) + "/tests/data/baseline_run";

BOOST_AUTO_TEST_CASE(its_records_read_and_write_back_its_bytes) {
  for (const char* name : {"summary.json", "base/summary.json"}) {
    const std::string path = baseline_run + "/" + name;
    BOOST_TEST(file_text(summary_json(read_summary(path))) == slurp(path), name);
  }
  const std::string manifest = baseline_run + "/manifest.json";
  BOOST_TEST(file_text(manifest_json(read_manifest(manifest))) == slurp(manifest));
}

BOOST_AUTO_TEST_CASE(its_baseline_reads_field_for_field) {
  const Json j = Json::parse(slurp(baseline_run + "/summary.json"));
  const Summary s = read_summary(baseline_run + "/summary.json");
  BOOST_TEST_REQUIRE(s.baseline.has_value());
  const Json& b = j["baseline"];
  BOOST_TEST(s.baseline->source == "base");
  BOOST_TEST(s.baseline->appeared_flags.size() == b["appeared"].get<std::size_t>());
  BOOST_TEST(s.baseline->vanished_flags.size() == b["vanished"].get<std::size_t>());
  BOOST_TEST(!s.baseline->appeared_flags.empty());
  BOOST_TEST(!s.baseline->vanished_flags.empty());
  BOOST_TEST(s.baseline->appeared_flags[0].method == "nlopt_slsqp");
  BOOST_TEST(s.baseline->vanished_flags[0].method == "ipopt");
  BOOST_TEST_REQUIRE(s.baseline->methods.size() == b["methods"].size());
  const auto& [name, ipopt] = s.baseline->methods[2];
  BOOST_TEST(name == "ipopt");
  BOOST_TEST(ipopt.ok_now == b["methods"]["ipopt"]["ok_now"].get<long long>());
  BOOST_TEST(ipopt.median_time_ratio == b["methods"]["ipopt"]["median_time_ratio"].get<double>());
  BOOST_TEST(ipopt.accuracy_regression == b["methods"]["ipopt"]["accuracy_regression"].get<bool>());
  BOOST_TEST_REQUIRE(s.flags[0].reproduce.has_value());
  BOOST_TEST(s.flags[0].reproduce->command.value_or("") ==
             j["flags"][0]["reproduce"].get<std::string>());
  BOOST_TEST_REQUIRE(s.triage.has_value());
  BOOST_TEST_REQUIRE(s.triage->size() == j["triage"].size());
  BOOST_TEST(s.triage->at(0).method == j["triage"][0]["method"].get<std::string>());
  BOOST_TEST(s.triage->at(0).edges == j["triage"][0]["edges"].get<std::vector<double>>());
  BOOST_TEST(s.triage->at(0).solves == j["triage"][0]["solves"].get<long long>());
  BOOST_TEST_REQUIRE(s.triage_limits.has_value());
  BOOST_TEST(s.triage_limits->total_budget_s == 120.0);
  BOOST_TEST(s.triage_limits->groups_found == j["triage_limits"]["groups_found"].get<long long>());
  BOOST_TEST_REQUIRE(s.tolerances.checks.has_value());
  BOOST_TEST(s.tolerances.checks->size() == j["tolerances"]["checks"].size());
  BOOST_TEST(s.tolerances.constants.size() == j["tolerances"].size() - 2);
}

// `report` on it now, against its baseline, from its directory (so that the baseline is named
// as it was), with the binary first on PATH (so that each flag's reproduce starts with a bare
// `arcverify`: shell_command.hpp): the same summary.json, byte for byte, as the checked-in one.
// That one is 0.2.0's with 0.3.0's one addition, the checks' `judged_rounding_ulps` among the
// tolerances; an older version's bytes still read and write back (main_run_directory's
// the_writers_give_back_its_bytes).
BOOST_AUTO_TEST_CASE(it_reports_the_same_summary_bytes) {
  TempDir t;
  const std::string bin = std::filesystem::path(ARCVERIFY_EXE).parent_path().string();
  const Run r = run_program("/bin/sh", "-c 'cd " + baseline_run + " && PATH=" + bin +
                                           ":$PATH exec arcverify report . --baseline base --out " +
                                           t.path + "/report'");
  BOOST_TEST(r.exit_code == 1, r.out << r.err);  // the tolerance too tight to pass
  BOOST_TEST(slurp(t.path + "/report/summary.json") == slurp(baseline_run + "/summary.json"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(round_trips)

// Writer -> reader -> writer gives the same bytes, with every optional part present.
BOOST_AUTO_TEST_CASE(a_merged_resumed_manifest_with_a_candidate) {
  Manifest m;
  m.versions = {{"arcverify", "9.9.9"}, {"git_revision", "0123456789ab"}, {"zlib", "1"}};
  m.command = "arcverify merge a b --out c";
  m.grid = {"g.toml", "00ff00ff00ff00ff", 7, "[grid]\nn = [3]\n\"quoted\" = \"\\u00e9\"\n"};
  m.methods = {"certified", "closed_form", "mine"};
  m.options = {{"certified", {{"samples", 32LL}, {"prove", 1LL}}}, {"closed_form", {}}};
  m.overrides = {{"ipopt", {{"mu_strategy", std::string("adaptive")}, {"tol", 1e-11}}}};
  m.case_timeout_s = 0.25;
  m.shard = {1, 1};
  m.jobs = 3;
  m.host = "node-7";
  m.start = "2026-12-17T23:00:00Z";
  m.end = std::nullopt;  // killed
  m.complete = false;
  m.resumed = {"2026-12-17T23:10:00Z", "2026-12-17T23:20:00Z"};
  // One candidate as a sweep records it, one by hand without the optional keys but with
  // hello_timeout_s, which no sweep writes.
  m.candidates = {{"mine",
                   {"python3", "m.py"},
                   2.5,
                   std::nullopt,
                   {{"SEED", "1"}},
                   "",
                   1,
                   Manifest::RecordedCandidate::Hello{"m", "0.1"}},
                  {"bare", {"./b"}, 1.0, 3.0, {}, "/tmp", std::nullopt, std::nullopt}};
  m.results = Manifest::ResultCount{5, 21};
  m.merged_from = std::vector<Manifest::MergedShard>{
      {"1/2", "a", "h1", "2026-12-17T22:00:00Z", "2026-12-17T22:30:00Z"},
      {"2/2", "b", "h2", "2026-12-17T22:01:00Z", std::nullopt}};
  const std::string text = file_text(manifest_json(m));
  const Manifest back = manifest_from_json(Json::parse(text), "round trip");
  BOOST_TEST(file_text(manifest_json(back)) == text);
  BOOST_TEST(back.versions == m.versions);
  BOOST_TEST(back.grid.text == m.grid.text);
  BOOST_TEST(!back.end.has_value());
  BOOST_TEST(back.resumed == m.resumed);
  BOOST_TEST_REQUIRE(back.merged_from.has_value());
  BOOST_TEST(back.merged_from->at(0).end.value_or("") == "2026-12-17T22:30:00Z");
  BOOST_TEST(!back.merged_from->at(1).end.has_value());
  BOOST_TEST(back.results->expected == 21);
  BOOST_TEST_REQUIRE(back.candidates.size() == 2u);
  BOOST_TEST(back.candidates[0].env == m.candidates[0].env);
  BOOST_TEST(back.candidates[0].hello->version == "0.1");
  BOOST_TEST(back.candidates[1].hello_timeout_s.value_or(0) == 3.0);
  BOOST_TEST(!back.candidates[1].protocol.has_value());
  BOOST_TEST(!back.candidates[1].hello.has_value());
  const Json written = Json::parse(text);
  BOOST_TEST(!written["candidates"][0].contains("hello_timeout_s"));
  BOOST_TEST(!written["candidates"][1].contains("hello"));
  // Without the parts a run adds at its end, none is written.
  m.results.reset();
  m.merged_from.reset();
  const Json bare = manifest_json(m);
  BOOST_TEST(!bare.contains("results"));
  BOOST_TEST(!bare.contains("merged_from"));
  BOOST_TEST(file_text(manifest_json(manifest_from_json(bare, "bare"))) == file_text(bare));
}

// A summary with every optional part and the numbers JSON has no words for (a subnormal, NaN,
// 1e300, a sum that is no short decimal), methods out of alphabetical order.
Summary summary_with_every_part() {
  Summary s;
  s.verdict = "FAIL: 1 new flags (1 known)";
  s.new_flags = 1;
  s.known_flags = 1;
  s.results = 4;
  Summary::MethodFigures f;
  f.results = 2;
  f.ok = 1;
  f.worst_error = 1.0000000000000002;
  f.median_error = 5e-324;  // the smallest subnormal
  f.total_time_s = 0.1 + 0.2;
  f.proved = 2;
  s.methods = {{"zeta", f}, {"alpha", Summary::MethodFigures{}}};  // not alphabetical
  s.flags = {{"n4_tf5_phi1_c1",
              {4, 5.0, 1.0, 1.0},
              "zeta",
              "s_max_error",
              "",
              2e-8,
              1e-8,
              false,
              "",
              "a-finding",
              std::nullopt},
             {"n3_tf5_phi1_c1",
              {3, 5.0, 1.0, 1.0},
              "alpha",
              "erratum",
              "e1",
              Summary::nan,
              0.0,
              true,
              "a-finding",
              "",
              std::nullopt}};
  s.registry = {{"a-finding", "why", 1, "at most 1", 1, 1, false}};
  s.tolerances = {{{"zeta", {1e-8, Summary::nan}}},
                  {{"end_velocity_rel", 1e-9}, {"bound_rounding", 1e-12}},
                  std::vector<std::pair<std::string, std::vector<std::string>>>{
                      {"status", {}}, {"infeasible", {"feasibility"}}}};
  s.flags[0].reproduce = Summary::Reproduce{"arcverify solve --n 4 --check"};
  s.flags[1].reproduce = Summary::Reproduce{std::nullopt};
  s.triage = std::vector<Summary::TriageGroup>{
      {"zeta", "s_max_error", 4, 5.0, 1.0, {0.25, 1e300}, 7, ""},
      {"zeta", "infeasible", 3, 0.5, 2.0, {}, 0, "not bisected: past the limit"}};
  s.triage_limits = Summary::TriageLimits{20, 40, 8, 1e-6, 10.0, 120.0, true, 2, 1};
  s.manifest.grid = {"default", "h", 2, "[grid]\n"};
  s.manifest.methods = {"zeta", "alpha"};
  s.manifest.start = "2026-12-17T23:00:00Z";
  Summary::MethodChange change;
  change.median_time_ratio = 2.5;
  change.worst_error_before = 1e-300;
  change.ok_before = 3;
  change.ok_now = 1;
  change.speed_regression = true;
  s.baseline = Summary::BaselineChange{"old", {s.flags[0]}, {}, {{"zeta", change}}};
  s.plots = Summary::Plots{0, "gnuplot not found"};
  return s;
}

BOOST_AUTO_TEST_CASE(a_summary_with_a_baseline_and_numbers_json_has_no_words_for) {
  Summary s = summary_with_every_part();
  const std::string text = file_text(summary_json(s));
  const Summary back = summary_from_json(Json::parse(text), "round trip");
  BOOST_TEST(file_text(summary_json(back)) == text);
  BOOST_TEST(back.methods[0].first == "zeta");
  BOOST_TEST(back.methods[0].second.median_error == 5e-324);
  BOOST_TEST(std::isnan(back.methods[1].second.worst_error));  // NaN: null, and back
  BOOST_TEST(std::isnan(back.flags[1].size));
  BOOST_TEST(back.flags[0].over_bound == "a-finding");
  BOOST_TEST(back.flags[0].problem.n == 4);
  BOOST_TEST_REQUIRE(back.baseline.has_value());
  BOOST_TEST(back.baseline->source == "old");
  BOOST_TEST(back.baseline->appeared_flags.size() == 1u);
  BOOST_TEST(back.baseline->appeared_flags[0].over_bound == "a-finding");
  BOOST_TEST(back.baseline->vanished_flags.empty());
  BOOST_TEST_REQUIRE(back.baseline->methods.size() == 1u);
  BOOST_TEST(back.baseline->methods[0].second.median_time_ratio == 2.5);
  BOOST_TEST(std::isnan(back.baseline->methods[0].second.worst_error_ratio));
  BOOST_TEST(back.baseline->methods[0].second.worst_error_before == 1e-300);
  BOOST_TEST(back.baseline->methods[0].second.ok_before == 3);
  BOOST_TEST(back.baseline->methods[0].second.speed_regression);
  BOOST_TEST(!back.baseline->methods[0].second.accuracy_regression);
  const Json written = Json::parse(text);
  BOOST_TEST(written["baseline"]["appeared"] == 1);  // the counts, from the lists
  BOOST_TEST(written["baseline"]["vanished"] == 0);
  BOOST_TEST(back.plots->problem == "gnuplot not found");
  BOOST_TEST(std::isnan(back.tolerances.methods[0].second.feasibility));
  BOOST_TEST(back.tolerances.constants[1].first == "bound_rounding");
  BOOST_TEST_REQUIRE(back.tolerances.checks.has_value());
  BOOST_TEST(back.tolerances.checks->at(1).second == std::vector<std::string>{"feasibility"});
  BOOST_TEST(back.flags[0].reproduce->command.value_or("") == "arcverify solve --n 4 --check");
  BOOST_TEST(!back.flags[1].reproduce->command.has_value());  // null: no one solve can
  BOOST_TEST(written["flags"][1]["reproduce"].is_null());
  BOOST_TEST_REQUIRE(back.triage.has_value());
  BOOST_TEST(back.triage->at(0).edges == (std::vector<double>{0.25, 1e300}));
  BOOST_TEST(back.triage->at(1).note == "not bisected: past the limit");
  BOOST_TEST(back.triage_limits->budget_spent);
  BOOST_TEST(back.triage_limits->not_bisectable_flags == 1);
  // Without baseline and plots (a summary before the report adds them), neither is written.
  s.baseline.reset();
  s.plots.reset();
  const Json bare = summary_json(s);
  BOOST_TEST(!bare.contains("baseline"));
  BOOST_TEST(!bare.contains("plots"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_records)

// The first bad key, by its path in the file.
BOOST_AUTO_TEST_CASE(are_refused_naming_the_file_and_the_first_bad_key) {
  const auto refusal = [](const auto& read) -> std::string {
    try {
      read();
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "(accepted)";
  };
  Json summary = raw("summary.json");
  summary["flags"][3].erase("kind");
  BOOST_TEST(refusal([&] { summary_from_json(summary, "S"); }) ==
             "S: key 'flags[].kind' missing: must be a string");
  summary = raw("summary.json");
  summary["manifest"]["shard"]["n"] = 0;
  BOOST_TEST(refusal([&] { summary_from_json(summary, "S"); }) ==
             "S: shard 1/0: must be K/N with 1 <= K <= N <= 1000000");
  summary = raw("summary.json");
  summary["methods"]["certified"]["worst_error"] = "small";
  BOOST_TEST(refusal([&] { summary_from_json(summary, "S"); }) ==
             "S: key 'methods.certified.worst_error' of another type: must be a number or null");
  Json manifest = raw("manifest.json");
  manifest["resumed"] = Json::array({1});
  BOOST_TEST(refusal([&] { manifest_from_json(manifest, "M"); }) ==
             "M: key 'resumed' must hold strings");
  manifest = raw("manifest.json");
  manifest["merged_from"] = Json::array({{{"shard", "1/1"}}});
  BOOST_TEST(refusal([&] { manifest_from_json(manifest, "M"); }) ==
             "M: key 'merged_from[].dir' missing: must be a string");
  manifest = raw("manifest.json");
  manifest["results"] = {{"lines", 1.5}, {"expected", 2}};
  BOOST_TEST(refusal([&] { manifest_from_json(manifest, "M"); }) ==
             "M: key 'results.lines' of another type: must be an integer");
}

BOOST_AUTO_TEST_SUITE_END()

// Whether the reference's interval was proved survives the result line both ways (the report
// reads it back from disk to raise `unproved` and count proved intervals); absent stays absent.
BOOST_AUTO_TEST_CASE(a_results_proved_field_round_trips) {
  for (const bool proved : {true, false}) {
    MethodResult r;
    r.method = "certified";
    r.status = Status::ok;
    r.proved = proved;
    const MethodResult back = result_from_json(Json::parse(result_to_json(r).dump()));
    BOOST_TEST_REQUIRE(back.proved.has_value(), proved);
    BOOST_TEST(*back.proved == proved);
  }
  MethodResult none;
  none.method = "closed_form";
  none.status = Status::ok;
  BOOST_TEST(!result_from_json(Json::parse(result_to_json(none).dump())).proved.has_value());
}

// A recorded option reads back typed (manifest.hpp's RecordedOptions): an integer, a number (a
// whole one included: the writer keeps its ".0") and a string, each as the option's type, and the
// grid a manifest records takes them without text; anything else is refused naming its key.
BOOST_AUTO_TEST_CASE(recorded_options_read_back_typed) {
  Grid grid = default_grid();
  add_override(grid.options, "ipopt.tol=1e-10");
  add_override(grid.options, "ipopt.max_iter=50");
  add_override(grid.options, "ipopt.mu_strategy=adaptive");
  add_override(grid.options, "ipopt.max_time_s=30");
  refresh_hash(grid);
  SweepOptions options;
  options.out_dir = "unused";
  Json j = manifest_json(new_manifest(grid, options));
  const Manifest m = manifest_from_json(j, "test");
  BOOST_TEST_REQUIRE(recorded_for(m.overrides, "ipopt"));
  const Options& ipopt = *recorded_for(m.overrides, "ipopt");
  BOOST_TEST_REQUIRE(ipopt.size() == 4u);
  BOOST_TEST(std::get<double>(option_value_of(ipopt, "tol")) == 1e-10);
  BOOST_TEST(std::get<long long>(option_value_of(ipopt, "max_iter")) == 50);
  BOOST_TEST(std::get<std::string>(option_value_of(ipopt, "mu_strategy")) == "adaptive");
  BOOST_TEST(std::get<double>(option_value_of(ipopt, "max_time_s")) == 30.0);
  BOOST_TEST_REQUIRE(recorded_for(m.options, "ipopt"));
  BOOST_TEST(std::get<double>(option_value_of(*recorded_for(m.options, "ipopt"), "tol")) == 1e-10);
  BOOST_TEST(recorded_grid(m, "test").hash == grid.hash);

  j["overrides"]["ipopt"]["tol"] = nlohmann::json::array({1});
  BOOST_CHECK_EXCEPTION(
      manifest_from_json(j, "manifest.json"), InvalidInput, [](const InvalidInput& e) {
        return std::string(e.what()).find("overrides.ipopt.tol") != std::string::npos;
      });
}

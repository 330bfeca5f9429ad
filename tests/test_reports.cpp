// Reports: a planted error is flagged and exits 1, selftest catches every fault, the errata
// are known and a clean run exits 0, the HTML is well-formed and holds every plot, no gnuplot
// still gives a report, the baseline diff, and the paper reproduction.
#define BOOST_TEST_MODULE reports
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "test_support.hpp"

using arcverify::test::occurrences;
using arcverify::test::run_arcverify;
using arcverify::test::slurp;
using arcverify::test::TempDir;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Both regimes, the default grid's methods (all but the slow limit_transcription, which
// test_optimizers covers, and nlopt_auglag); away from the switch so the known switch weaknesses
// stay out. nlopt_auglag's known line-search failure (the registry's auglag-lbfgs-line-search,
// bounded by a share of its results) comes and goes with the last digits of its start point, so
// on 36 cases its share is a coin toss about the bound (docs/science.md §5); a clean report cannot
// rest on it, and default_run reports nlopt_auglag on the default grid.
const char* const grid_text = R"(
[grid]
n = [3, 4, 6]
kappa = [0.3, 20.0, 3000.0]
tf = [1.0, 4.0]
c = [0.5, 2.0]
[run]
methods = ["closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp", "nlopt_cobyla",
           "nlopt_mma", "nlopt_isres", "physical_limit", "general_poly", "general_poly_slsqp"]
)";
constexpr std::size_t grid_methods = 11;

std::string sweep(const TempDir& t, const std::string& name, const std::string& text) {
  std::ofstream(t.path + "/" + name + ".toml") << text;
  const auto r = run_arcverify("sweep -q --grid " + t.path + "/" + name + ".toml --out " + t.path +
                               "/" + name);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  return t.path + "/" + name;
}

// Plot scratch directories (arcverify-plot-*) in the temporary directory.
// What is left in DIR: the reports below run with TMPDIR=DIR, a directory of this test's own,
// so that the plots other tests draw meanwhile (ctest -j) cannot be counted as ours.
long entries_in(const std::string& dir) {
  return static_cast<long>(std::distance(fs::directory_iterator(dir), {}));
}

// An attribute of <testsuites>, and the sums of the same attributes over the <testsuite>s.
long long attribute(const std::string& tag, const std::string& name) {
  const std::regex pattern(" " + name + "=\"([0-9]+)\"");
  std::smatch m;
  return std::regex_search(tag, m, pattern) ? std::stoll(m[1]) : 0;
}
long long junit_top_level(const std::string& junit, const std::string& name) {
  const auto start = junit.find("<testsuites");
  return attribute(junit.substr(start, junit.find('>', start) - start), name);
}
std::map<std::string, long long> junit_suite_sums(const std::string& junit) {
  std::map<std::string, long long> sums{{"tests", 0}, {"failures", 0}, {"skipped", 0}};
  for (auto at = junit.find("<testsuite "); at != std::string::npos;
       at = junit.find("<testsuite ", at + 1)) {
    const std::string tag = junit.substr(at, junit.find('>', at) - at);
    for (auto& [name, sum] : sums) sum += attribute(tag, name);
  }
  return sums;
}

}  // namespace

BOOST_AUTO_TEST_CASE(clean_run_exits_0_errata_known_html_well_formed_with_every_plot) {
  TempDir t;
  const auto dir = sweep(t, "clean", grid_text);
  const auto r = run_arcverify("report " + dir);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  const json summary = json::parse(slurp(dir + "/summary.json"));
  BOOST_TEST(summary["new_flags"].get<int>() == 0);
  for (const char* erratum : {"erratum-end-condition-power", "erratum-second-term-sign",
                              "erratum-examples-missing-c", "erratum-strict-inequality"}) {
    bool matched = false;
    for (const auto& k : summary["registry"]) {
      if (k["id"] == erratum) matched = k["matched"].get<int>() > 0;
    }
    BOOST_TEST(matched, erratum << " not matched as known");
  }
  const std::string html = slurp(dir + "/report.html");
  BOOST_TEST(std::system(("xmllint --noout " + dir + "/report.html").c_str()) == 0,
             "report.html is not well-formed XML");
  for (const char* id : {"id=\"fig2\"", "id=\"regime\"", "id=\"errors\"", "id=\"time\"",
                         "id=\"profile-performance\"", "id=\"profile-accuracy\"", "id=\"contents\"",
                         "id=\"method-nlopt_cobyla\""}) {
    BOOST_TEST(html.find(id) != std::string::npos, id);
  }
  // figure 2, regime, errors, time, best possible, and the two profiles
  BOOST_TEST(occurrences(html, "<svg") == 7u);
  // Every in-page link names an element of the page (the contents, a flag to its method).
  std::size_t links = 0;
  for (std::size_t at = html.find("href=\"#"); at != std::string::npos;
       at = html.find("href=\"#", at + 1), ++links) {
    const std::size_t from = at + 7;
    const std::string id = html.substr(from, html.find('"', from) - from);
    BOOST_TEST(html.find("id=\"" + id + "\"") != std::string::npos, "#" << id << " names nothing");
  }
  BOOST_TEST(links > 10u);
  const std::string profiles = slurp(dir + "/profiles.csv");
  BOOST_TEST(profiles.rfind("method,profile,x,fraction,lo,hi\n", 0) == 0u);
  for (const char* row : {"\nipopt,performance,1,", "\nnlopt_isres,accuracy,1e-16,"}) {
    BOOST_TEST(profiles.find(row) != std::string::npos, row);
  }
  BOOST_TEST(html.find("http://") == html.find("http://www.w3.org"), "external reference");
  const std::string md = slurp(dir + "/report.md");
  for (const char* method : {"closed_form", "paper_printed", "certified", "ipopt", "nlopt_slsqp",
                             "nlopt_cobyla", "nlopt_mma", "nlopt_isres"}) {
    BOOST_TEST(md.find("| " + std::string(method) + " |") != std::string::npos, method);
  }
  BOOST_TEST(std::system(("xmllint --noout " + dir + "/junit.xml").c_str()) == 0);
  // One test case per (method, check), whatever the number of cases: each pair once, and every
  // method's status among them.
  const std::string junit = slurp(dir + "/junit.xml");
  std::set<std::string> pairs;
  for (auto at = junit.find("<testcase "); at != std::string::npos;
       at = junit.find("<testcase ", at + 1)) {
    const std::string tag = junit.substr(at, junit.find('>', at) - at);
    BOOST_TEST(pairs.insert(tag.substr(0, tag.find(" time"))).second, tag);
  }
  BOOST_TEST(occurrences(junit, "name=\"status\"") == grid_methods - 1);  // all but the printed
  const std::string csv = slurp(dir + "/results.csv");
  BOOST_TEST(occurrences(csv, "\n") == 1u + 36u * grid_methods);
}

BOOST_AUTO_TEST_CASE(planted_error_is_flagged_exit_1_and_in_the_baseline_diff) {
  TempDir t;
  const auto dir = sweep(t, "clean", grid_text);
  BOOST_TEST_REQUIRE(run_arcverify("report " + dir).exit_code == 0);
  // One nlopt_slsqp result's s_max and lambda1 made 1e-4 too large: two new flags, one row.
  const std::string bad = t.path + "/bad";
  fs::create_directories(bad);
  fs::copy_file(dir + "/manifest.json", bad + "/manifest.json");
  std::ifstream in(dir + "/results.jsonl");
  std::ofstream out(bad + "/results.jsonl");
  std::string line, planted_case;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    if (planted_case.empty() && j["method"] == "nlopt_slsqp") {
      j["s_max"] = j["s_max"].get<double>() * (1.0 + 1e-4);
      j["lambda1"] = j["lambda1"].get<double>() * (1.0 + 1e-4);
      planted_case = j["case_id"];
    }
    out << j.dump() << "\n";
  }
  out.close();
  const auto r = run_arcverify("report " + bad + " --baseline " + dir);
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  const json summary = json::parse(slurp(bad + "/summary.json"));
  BOOST_TEST(summary["new_flags"].get<int>() == 2);
  bool found = false;
  for (const auto& f : summary["flags"]) {
    if (!f["known"].get<bool>() && f["kind"] == "s_max_error") {
      found = f["case_id"] == planted_case && f["method"] == "nlopt_slsqp" &&
              std::abs(f["size"].get<double>() - 1e-4) < 1e-6;
    }
  }
  BOOST_TEST(found, "the planted s_max error is not the new flag");
  BOOST_TEST(summary["baseline"]["appeared"].get<int>() == 2);
  BOOST_TEST(summary["baseline"]["vanished"].get<int>() == 0);
  // The same baseline from the history store: the same diff.
  const std::string db = t.path + "/history.sqlite";
  const auto added = run_arcverify("history add " + dir + " --db " + db);
  BOOST_TEST_REQUIRE(added.exit_code == 0, added.err);
  const auto from_store = run_arcverify("report " + bad + " --out " + t.path + "/bad-vs-store" +
                                        " --baseline-db " + db + " --baseline-run latest");
  BOOST_TEST(from_store.exit_code == 1, from_store.err);
  const json stored = json::parse(slurp(t.path + "/bad-vs-store/summary.json"));
  BOOST_TEST(stored["baseline"]["source"] == db + " run 1");
  BOOST_TEST(stored["baseline"]["appeared_flags"] == summary["baseline"]["appeared_flags"]);
  BOOST_TEST(stored["baseline"]["methods"] == summary["baseline"]["methods"]);
  // JUnit has a test case per (method, check): the planted row's two new flags fail two checks
  // of nlopt_slsqp, each naming the planted case; the known errata are one skip; the top level's
  // counts are the sums of the suites'.
  const std::string junit = slurp(bad + "/junit.xml");
  BOOST_TEST(occurrences(junit, "<failure") == 2u);
  for (const std::string check : {"s_max_error", "lambda1_error"}) {
    const auto at = junit.find("classname=\"arcverify.nlopt_slsqp\" name=\"" + check + "\">");
    BOOST_TEST_REQUIRE(at != std::string::npos, check);
    const std::string failure = junit.substr(at, junit.find("</testcase>", at) - at);
    BOOST_TEST(
        failure.find("<failure message=\"1 new of 1 flags over 36 results\">") != std::string::npos,
        failure);
    BOOST_TEST(failure.find(planted_case + ": 1.00e-04") != std::string::npos, failure);
  }
  // The known errata: one check, skipped.
  BOOST_TEST(occurrences(junit, "name=\"erratum\"") == 1u);
  BOOST_TEST(junit.find("name=\"erratum\">\n      <skipped message=\"") != std::string::npos);
  const auto sums = junit_suite_sums(junit);
  BOOST_TEST(junit_top_level(junit, "failures") == 2);
  BOOST_TEST(junit_top_level(junit, "failures") == sums.at("failures"));
  BOOST_TEST(junit_top_level(junit, "skipped") == sums.at("skipped"));
  BOOST_TEST(junit_top_level(junit, "tests") == sums.at("tests"));
}

// The plots (docs/design.md §4.6) of many results aggregate over (n, kappa) cells, so that
// report.html does not grow with the grid. At 2,500 distinct (n, kappa) pairs (10 n x 250 kappa)
// each is a point of its own; at 2,510 they are binned: 50 kappa bins, at most 500 points.
BOOST_AUTO_TEST_CASE(plots_aggregate_over_cells_past_the_exact_limit) {
  TempDir t;
  for (const int kappas : {250, 251}) {
    const std::string grid = "[grid]\nn = { range = [3, 12] }\nkappa = { logspace = [0.01, 1e6, " +
                             std::to_string(kappas) +
                             "] }\ntf = [1.0]\nc = [1.0]\n[run]\nmethods = [\"certified\", "
                             "\"closed_form\"]\n[options.certified]\nprove = 0\n";
    const auto dir = sweep(t, "cells" + std::to_string(kappas), grid);
    const auto r = run_arcverify("report " + dir);
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
    const std::string html = slurp(dir + "/report.html");
    const auto at = html.find("<figure id=\"errors\">");
    BOOST_TEST_REQUIRE(at != std::string::npos);
    const std::string figure = html.substr(at, html.find("</figure>", at) - at);
    const auto points = occurrences(figure, "<use xlink:href='#gpPt4' transform");  // squares
    BOOST_TEST_CONTEXT(kappas << " kappa values, " << points << " points") {
      if (kappas == 250) {
        BOOST_TEST(points == 2500u);
        BOOST_TEST(figure.find("per (n, kappa),") != std::string::npos);
      } else {
        BOOST_TEST(points <= 500u);
        BOOST_TEST(points >= 400u);
        BOOST_TEST(figure.find("per cell of 50 logarithmic kappa bins") != std::string::npos);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(without_gnuplot_the_report_is_written_without_plots) {
  TempDir t;
  const auto dir = sweep(t, "clean", grid_text);
  const std::string scratch = t.path + "/tmp";
  fs::create_directories(scratch);
  setenv("TMPDIR", scratch.c_str(), 1);
  const auto r = run_arcverify("report " + dir + " --out " + t.path + "/noplots");
  BOOST_TEST_REQUIRE(r.exit_code == 0);  // with gnuplot, for contrast below
  setenv("ARCVERIFY_GNUPLOT", "/nonexistent/gnuplot", 1);
  const auto none = run_arcverify("report " + dir + " --out " + t.path + "/noplots --force");
  unsetenv("ARCVERIFY_GNUPLOT");
  unsetenv("TMPDIR");
  BOOST_TEST(none.exit_code == 0, none.err);
  BOOST_TEST(none.err.find("gnuplot not found") != std::string::npos, none.err);
  const std::string html = slurp(t.path + "/noplots/report.html");
  BOOST_TEST(html.find("Plots not written") != std::string::npos);
  BOOST_TEST(occurrences(html, "<svg") == 0u);
  BOOST_TEST(std::system(("xmllint --noout " + t.path + "/noplots/report.html").c_str()) == 0);
  BOOST_TEST(entries_in(scratch) == 0, "plot scratch directories left behind");
  std::size_t files = std::distance(fs::directory_iterator(t.path + "/noplots"), {});
  // report.md, report.html, results.csv, summary.json, junit.xml, profiles.csv
  BOOST_TEST(files == 6u);
}

BOOST_AUTO_TEST_CASE(selftest_catches_every_planted_fault) {
  const auto r = run_arcverify("selftest");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(occurrences(r.out, " caught ") == 4u, r.out);
  BOOST_TEST(r.out.find("MISSED") == std::string::npos, r.out);
  BOOST_TEST(r.out.find("0 new flags") != std::string::npos, r.out);
}

BOOST_AUTO_TEST_CASE(paper_reproduces_the_example_and_fig2) {
  TempDir t;
  const auto r = run_arcverify("paper --out " + t.path + "/paper");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("REPRODUCED") == 0u, r.out);
  // docs/science.md §4: 10/3 against sqrt(25) + pi/2 - varpi = 3.94874 (84.4 %); degrees 3, 4, 5.
  BOOST_TEST(r.out.find("BEST POSSIBLE: the example's best, 3.3333 m (n = 3), is 84.4 % of the "
                        "physical limit 3.9487 m (any trajectory); the best polynomials of "
                        "degree 3, 4, 5 reach 3.3333, 3.3333, 3.5 m") != std::string::npos,
             r.out);
  const std::string html = slurp(t.path + "/paper/paper.html");
  BOOST_TEST(occurrences(html, "<svg") == 1u);
  for (const char* erratum :
       {"end-condition-power", "second-term-sign", "examples-missing-c", "strict-inequality"}) {
    BOOST_TEST(html.find(erratum) != std::string::npos, erratum);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_to_report_exits_2) {
  const auto r = run_arcverify("report /nonexistent/dir");
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(r.err.find("/nonexistent/dir") != std::string::npos, r.err);
}

// docs/science.md §4 at the paper's example (kappa = 25, c = 1): the section's row for n = 5 holds
// the two-term optimum 1.25, the best quintic 3.5 and the limit 3.94874 (its closed form).
BOOST_AUTO_TEST_CASE(the_best_possible_section_reports_the_papers_example) {
  TempDir t;
  const auto dir = sweep(t, "best", R"([grid]
n = [3, 5]
kappa = [25.0]
tf = [5.0]
c = [1.0]
[run]
methods = ["certified", "physical_limit", "general_poly_slsqp"]
)");
  const auto r = run_arcverify("report " + dir);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  const std::string md = slurp(dir + "/report.md");
  BOOST_TEST(md.find("## How far from the best possible") != std::string::npos);
  BOOST_TEST(
      md.find("| 5 | 1 | 31.7 % - 31.7 % | 88.6 % - 88.6 % | 25 | 1.25 | 3.5 | 3.94874 | - |") !=
          std::string::npos,
      md.substr(md.find("## How far")));
  BOOST_TEST(md.find("| 3 | 1 | 84.4 % - 84.4 % | 84.4 % - 84.4 % | 25 | 3.33333 | 3.33333 | "
                     "3.94874 | - |") != std::string::npos);
  BOOST_TEST(md.find("Best n inside the two-term family, over the 1 kappa values: 3.") !=
             std::string::npos);
  const std::string html = slurp(dir + "/report.html");
  BOOST_TEST(html.find("<figure id=\"best-possible\">\n<svg") != std::string::npos);
  BOOST_TEST(r.err.find("plots") == std::string::npos, r.err);  // a grid without optimizers
}

// A known finding (docs/design.md §5) past its bound fails the run and the report says so. The
// shipped registry with the strict-inequality erratum (36 of 36 cases here) bounded at 35 and
// at 36: one past it fails, at it passes.
BOOST_AUTO_TEST_CASE(a_known_finding_past_its_bound_fails_the_run) {
  TempDir t;
  const auto dir = sweep(t, "bounded", grid_text);
  const std::string shipped = slurp(ARCVERIFY_SOURCE_DIR "/reports/known_findings.toml");
  const std::string entry = "detail = \"strict-inequality\"\n";
  BOOST_TEST_REQUIRE(shipped.find(entry) != std::string::npos);
  for (const int bound : {36, 35}) {
    std::string text = shipped;
    text.replace(text.find(entry), entry.size(),
                 entry + "max_count = " + std::to_string(bound) + "\n");
    const std::string registry =
        arcverify::test::write_file(t.path, "registry-" + std::to_string(bound) + ".toml", text);
    const std::string out = t.path + "/rep-" + std::to_string(bound);
    const auto r = run_arcverify("report " + dir + " --out " + out + " --registry " + registry);
    BOOST_TEST_CONTEXT("max_count = " << bound) {
      BOOST_TEST(r.exit_code == (bound == 36 ? 0 : 1), r.out << r.err);
      const std::string md = slurp(out + "/report.md");
      const bool said =
          md.find(
              "**Known finding erratum-strict-inequality exceeded its bound: "
              "36 > 35** (at most 35); the 1 flags past it are new.") != std::string::npos;
      BOOST_TEST(said == (bound == 35));
    }
  }
}

// Named variants (docs/design.md §4.1): a method under a name of its own with other defaults is a
// row of its own in the tables, the plots and JUnit, its results echo its options; a bad one is
// refused.
BOOST_AUTO_TEST_CASE(a_named_variant_is_a_method_of_its_own_everywhere) {
  TempDir t;
  const std::string grid = R"(
[grid]
n = [3, 5]
kappa = [0.5, 1e4]
tf = [5.0]
c = [1.0]
[run]
methods = ["certified", "ipopt"]
[variants.ipopt_adaptive]
method = "ipopt"
options = { mu_strategy = "adaptive" }
)";
  std::ofstream(t.path + "/v.toml") << grid;
  const auto r = run_arcverify("run -q --grid " + t.path + "/v.toml --out " + t.path + "/run");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  std::ifstream in(t.path + "/run/results.jsonl");
  int variant_results = 0;
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line);
    if (j["method"] != "ipopt_adaptive") continue;
    ++variant_results;
    BOOST_TEST(j["status"] == "ok");
    BOOST_TEST(j["options"]["mu_strategy"] == "adaptive");
  }
  BOOST_TEST(variant_results == 4);
  BOOST_TEST(slurp(t.path + "/run/report.md").find("| ipopt_adaptive |") != std::string::npos);
  const std::string html = slurp(t.path + "/run/report.html");
  const auto time_plot = html.find("id=\"time\"");
  BOOST_TEST_REQUIRE(time_plot != std::string::npos);
  BOOST_TEST(html.find("ipopt_adaptive", time_plot) != std::string::npos);  // in the time plot
  BOOST_TEST(slurp(t.path + "/run/junit.xml").find("name=\"arcverify.ipopt_adaptive\"") !=
             std::string::npos);
  for (const auto& [body, message] : std::vector<std::pair<std::string, std::string>>{
           {"method = \"nope\"\n", "method 'nope' is not a method of the catalogue"},
           {"method = \"certified\"\n", "certified is the reference"},
           {"method = \"ipopt\"\noptions = { mu_strategy = \"sideways\" }\n", "mu_strategy"},
           {"method = \"ipopt\"\nwhat = 1\n", "unknown key; allowed: method, options"}}) {
    std::ofstream(t.path + "/bad.toml")
        << grid.substr(0, grid.find("[variants")) + "[variants.v]\n" + body;
    const auto bad = run_arcverify("run -q --grid " + t.path + "/bad.toml --out " + t.path + "/b");
    BOOST_TEST(bad.exit_code == 2, body << bad.err);
    BOOST_TEST(bad.err.find(message) != std::string::npos, body << bad.err);
    BOOST_TEST(!fs::exists(t.path + "/b"));
  }
}

// One result short is INCOMPLETE as much as many are: the verdict line says so and names the
// count, and the exit code is 1 (a sweep of closed_form on one case is 1 result; deleting its
// line leaves 0 of 1, and a second case keeps the file non-empty).
BOOST_AUTO_TEST_CASE(a_single_missing_result_makes_the_run_incomplete) {
  TempDir t;
  const auto dir = sweep(t, "one-short",
                         "[grid]\nn = [4]\nkappa = [2.0, 20.0]\ntf = [1.0]\nc = "
                         "[1.0]\n[run]\nmethods = [\"closed_form\"]\n");
  const std::string results = dir + "/results.jsonl";
  std::ifstream in(results);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  in.close();
  BOOST_TEST_REQUIRE(!second.empty());
  std::ofstream(results, std::ios::trunc) << first << "\n";
  const auto r = run_arcverify("report " + dir + " --out " + t.path + "/report");
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(r.out.find("INCOMPLETE: 1 of 2 results missing") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("PASS") == std::string::npos, r.out);
}

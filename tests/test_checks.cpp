// The table of checks (checks.hpp): it holds every kind the comparison raises, under the names
// results have always used; a check added to the table alone reaches JUnit, the report's
// tolerance table, summary.json's tolerances and `arcverify checks`, because each of them is
// made from the table they are given. (That the comparison raises every kind of the table is
// test_compare's last test; that the enum and the table agree is a static_assert.)
#define BOOST_TEST_MODULE checks
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"
#include "junit.hpp"
#include "report_document.hpp"
#include "summary_json.hpp"

using namespace arcverify;

namespace {

const Problem example{4, 5.0, 1.0, 1.0};

// A check the build does not have, appended to a copy of the table.
constexpr auto planted_kind = static_cast<CheckKind>(200);
std::vector<CheckSpec> table_with_planted_check() {
  std::vector<CheckSpec> table(check_table().begin(), check_table().end());
  table.push_back({planted_kind,
                   "planted_check",
                   check_target::subject,
                   {ToleranceName::claim_rel},
                   "",
                   "a check the test adds to the table only"});
  return table;
}

// The reference and the closed form on the paper's example, the closed form exact.
Comparison example_comparison() {
  MethodResult ref = run_method(*find_method(reference_method()), example, {});
  BOOST_TEST_REQUIRE((ref.status == Status::ok));
  MethodResult closed = ref;
  closed.method = "closed_form";
  closed.lambda2_interval.reset();
  return compare(
      std::vector<ResultRow>{{case_id(example), example, ref}, {case_id(example), example, closed}},
      {}, {});
}

std::string report_markdown(const Comparison& cmp, std::span<const CheckSpec> checks) {
  Manifest manifest;
  manifest.grid.source = "test";
  manifest.grid.hash = "0";
  manifest.versions = {{"arcverify", "test"}, {"git_revision", "test"}};
  manifest.end = "now";
  const std::string verdict = "PASS", registry = "none", none;
  const std::vector<reports::Plot> plots;
  const reports::BaselineDiff baseline;
  const ToleranceOverrides overrides;
  const std::vector<reports::ProfileCurve> profiles;
  const reports::ReproduceContext reproduce;
  const reports::Triage triage;
  return reports::to_markdown(
      reports::report_document({cmp, manifest, verdict, registry, plots, none, baseline, none,
                                overrides, profiles, reproduce, triage, checks}));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_table_holds_every_kind_under_the_names_results_use) {
  const std::vector<std::string> names{
      "status",         "reference",     "unproved",       "s_max_error",
      "lambda1_error",  "lambda2_error", "infeasible",     "end_velocity",
      "consistency",    "active_bound",  "claim",          "erratum",
      "below_two_term", "above_limit",   "brackets_apart", "transcription_gap"};
  BOOST_TEST_REQUIRE(check_table().size() == names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto kind = static_cast<CheckKind>(i);
    BOOST_TEST(check_name(kind) == names[i]);
    BOOST_TEST((check_spec(kind).kind == kind));
    BOOST_TEST(!check_spec(kind).meaning.empty());
    BOOST_TEST(check_spec(kind).targets != 0);
  }
  // Every tolerance is some check's, so each is printed with a check in the report.
  std::set<ToleranceName> used;
  for (const auto& c : check_table()) {
    for (const auto& t : c.tolerances) {
      if (t) used.insert(*t);
    }
  }
  for (const auto& t : tolerance_table()) {
    if (t.name == ToleranceName::certified_interval_width) continue;  // the reference's own
    BOOST_TEST(used.count(t.name) == 1u, t.key);
  }
}

BOOST_AUTO_TEST_CASE(the_tolerances_json_keeps_its_keys_and_names_every_constant) {
  const Json j = tolerances_json({});
  for (const char* key :
       {"methods", "end_velocity_rel", "consistency_exact", "certified_interval_width",
        "bound_rounding", "transcription_gap_factor", "claim_rel", "consistency_optimizer_factor",
        "closed_form_vs_certified", "checks"}) {
    BOOST_TEST(j.contains(key), key);
  }
  BOOST_TEST(j["bound_rounding"].get<double>() == 1e-12);
  BOOST_TEST(j["transcription_gap_factor"].get<double>() == 2.0);
  BOOST_TEST(j["methods"]["ipopt"]["s_max_rel"].get<double>() == 1e-8);
  BOOST_TEST(j["checks"]["transcription_gap"].dump() == R"(["transcription_gap_factor"])");
}

BOOST_AUTO_TEST_CASE(a_check_added_to_the_table_only_reaches_every_output) {
  const auto planted = table_with_planted_check();
  Comparison cmp = example_comparison();
  BOOST_TEST_REQUIRE(cmp.new_flags == 0);

  // JUnit: a test case for it in the suite of every method it applies to, and none without it.
  const std::string testcase = R"(classname="arcverify.closed_form" name="planted_check")";
  BOOST_TEST(reports::junit_xml(cmp, planted).find(testcase) != std::string::npos);
  BOOST_TEST(reports::junit_xml(cmp).find("planted_check") == std::string::npos);
  BOOST_TEST(reports::junit_xml(cmp, planted)
                 .find(R"(classname="arcverify.certified" name="planted_check")") ==
             std::string::npos);
  // ... and a flag of its kind fails that test case.
  Flag flag;
  flag.case_id = case_id(example), flag.problem = example, flag.method = "closed_form";
  flag.kind = planted_kind, flag.size = 1.0, flag.tolerance = 0.5;
  cmp.flags.push_back(flag);
  const std::string xml = reports::junit_xml(cmp, planted);
  BOOST_TEST(xml.find(testcase + ">\n      <failure") != std::string::npos);
  cmp.flags.pop_back();

  // The report's tolerance table: the check with its tolerance's name and value.
  const std::string report = report_markdown(cmp, planted);
  BOOST_TEST(report.find("| planted_check | subject | claim_rel = 1.00e-12 |") !=
             std::string::npos);
  BOOST_TEST(report_markdown(cmp, check_table()).find("planted_check") == std::string::npos);

  // summary.json's tolerances and `arcverify checks`.
  BOOST_TEST(tolerances_json({}, planted)["checks"]["planted_check"].dump() == R"(["claim_rel"])");
  BOOST_TEST(!tolerances_json({})["checks"].contains("planted_check"));
  BOOST_TEST(checks_markdown(planted).find(
                 "| `planted_check` | subject | claim_rel = 1e-12 | a check the test adds to the "
                 "table only |") != std::string::npos);
  BOOST_TEST(checks_markdown().find("planted_check") == std::string::npos);
  BOOST_TEST(checks_json(planted)["checks"].back()["kind"] == "planted_check");
}

BOOST_AUTO_TEST_CASE(the_markdown_is_one_row_per_check_with_every_tolerance_named) {
  const std::string md = checks_markdown();
  BOOST_TEST(md.rfind("| kind | applies to | tolerance (name = value) | meaning |\n|---|", 0) ==
             0u);
  std::size_t rows = 0;
  for (std::size_t at = md.find("\n| `"); at != std::string::npos; at = md.find("\n| `", at + 1)) {
    ++rows;
  }
  BOOST_TEST(rows == check_kind_count);
  for (const char* text :
       {"| `transcription_gap` | bound (transcription) | transcription_gap_factor = 2 ",
        "| `claim` | candidate (claims an s_max) | claim_rel = 1e-12 |",
        "| `above_limit` | bound | bound_rounding = 1e-12 |",
        "| `s_max_error` | subject, optimizer | s_max_rel = per method |"}) {
    BOOST_TEST(md.find(text) != std::string::npos, text);
  }
}

BOOST_AUTO_TEST_CASE(the_report_prints_every_tolerance) {
  const std::string report = report_markdown(example_comparison(), check_table());
  const std::vector<std::string> rows{
      "| above_limit | bound | bound_rounding = 1.00e-12 |",
      "| transcription_gap | bound (transcription) | transcription_gap_factor = 2.00e+00 |",
      "| claim | candidate (claims an s_max) | claim_rel = 1.00e-12 |",
      "| s_max_error | ipopt | s_max_rel = 1.00e-08 |",
      "| infeasible | nlopt_isres | feasibility = 1.00e-06 |"};
  for (const auto& text : rows) {
    BOOST_TEST(report.find(text) != std::string::npos, text);
  }
}

// A figure over no data is none: summary.json writes null for the worst error of a method
// without an ok result (0.0 would read as perfect), and a number for one that has them.
BOOST_AUTO_TEST_CASE(summary_json_has_no_worst_error_over_no_ok_result) {
  MethodResult ref = run_method(*find_method(reference_method()), example, {});
  MethodResult failed = ref;
  failed.method = "ipopt";
  failed.status = Status::failed;
  failed.lambda2_interval.reset();
  const Comparison cmp = compare(
      std::vector<ResultRow>{{case_id(example), example, ref}, {case_id(example), example, failed}},
      {}, {});
  const Json summary = summary_json(reports::summary_of(cmp, Manifest{}, "FAIL", {}));
  BOOST_TEST(summary["methods"]["ipopt"]["worst_error"].is_null());
  BOOST_TEST(summary["methods"]["ipopt"]["worst_violation"].is_null());
  BOOST_TEST(summary["methods"]["certified"]["worst_error"].is_number());
}

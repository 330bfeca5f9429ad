// The command line: the JSON contract on the paper's example, and bad input rejected with exit
// code 2, one line on stderr naming the value, nothing on stdout.
#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using arcverify::test::rel_diff;
using arcverify::test::run_arcverify;

BOOST_AUTO_TEST_CASE(solve_json_paper_example_n4) {
  const auto r = run_arcverify("solve --n 4 --tf 5 --phi 1 --c 1 --format json");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["case"]["kappa"].get<double>() == 25.0);
  int seen = 0;
  for (const auto& m : j["results"]) {
    for (const char* key : {"method", "status", "message", "lambda1", "lambda2", "s_max",
                            "active_bound", "max_accel_ratio", "max_accel_at", "end_velocity",
                            "iterations", "evaluations", "wall_time_s", "options"}) {
      BOOST_TEST(m.contains(key), m["method"] << " lacks " << key);
    }
    const auto method = m["method"].get<std::string>();
    if (method == "closed_form" || method == "certified") {
      ++seen;
      BOOST_TEST(rel_diff(m["lambda2"].get<double>(), 1.0 / 15) <= 1e-15, method);
      BOOST_TEST(rel_diff(m["s_max"].get<double>(), 25.0 / 12) <= 1e-15, method);
    }
    if (method == "certified") BOOST_TEST(m.contains("lambda2_interval"));
  }
  BOOST_TEST(seen == 2);
}

BOOST_AUTO_TEST_CASE(table_and_help) {
  const auto table = run_arcverify("solve --n 5 --tf 5 --phi 1 --c 1 --method closed_form");
  BOOST_TEST(table.exit_code == 0);
  BOOST_TEST(table.out.find("closed_form") != std::string::npos);
  BOOST_TEST(table.out.find("1.25") != std::string::npos);
  for (const char* args : {"--help", "solve --help", "--version"}) {
    const auto help = run_arcverify(args);
    BOOST_TEST(help.exit_code == 0, args);
    BOOST_TEST(!help.out.empty(), args);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_exit_2_one_line_naming_the_value) {
  struct Bad {
    const char* args;
    const char* named;  // must appear in the message
  };
  const Bad cases[] = {
      {"--n 2 --tf 5 --phi 1 --c 1", "n"},
      {"--n 3.5 --tf 5 --phi 1 --c 1", "3.5"},
      {"--n 4 --tf -1 --phi 1 --c 1", "tf"},
      {"--n 4 --tf 0 --phi 1 --c 1", "tf"},
      {"--n 4 --tf nan --phi 1 --c 1", "tf"},
      {"--n 4 --tf inf --phi 1 --c 1", "tf"},
      {"--n 4 --tf 5 --phi -2 --c 1", "phi"},
      {"--n 4 --tf 5 --phi 0 --c 1", "phi"},
      {"--n 4 --tf 5 --phi 1 --c -1", "c"},
      {"--n 4 --tf 5 --phi 1 --c nan", "c"},
      {"--n 4 --tf 5 --phi 1 --c 1 --method bogus", "bogus"},
      {"--n 4 --tf 5 --phi 1 --c 1 --option certified.bogus=1", "bogus"},
      {"--n 4 --tf 5 --phi 1 --c 1 --option certified.samples=abc", "abc"},
      {"--n 4 --tf 5 --phi 1 --c 1 --format xml", "xml"},
      {"--n 4 --tf 5 --phi 1 --c 1 --unknown-flag", "unknown-flag"},
  };
  for (const auto& bad : cases) {
    const auto r = run_arcverify(std::string("solve ") + bad.args);
    BOOST_TEST_CONTEXT(bad.args << " -> stderr: " << r.err) {
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(r.out.empty());
      BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      BOOST_TEST(r.err.find(bad.named) != std::string::npos);
    }
  }
}

// nlopt:NAME on the command line (docs/design.md §2.8): two algorithms that fit solve the paper's
// example (n = 5: 1.25 m, hand-derived) within their family's tolerances (MMA's 1e-7, ISRES's
// 1e-2); one that cannot take the constraint is refused with exit 2 and the list of those that can.
BOOST_AUTO_TEST_CASE(solve_takes_any_nlopt_algorithm_that_fits_and_refuses_one_that_does_not) {
  const auto r = run_arcverify(
      "solve --n 5 --tf 5 --phi 1 --c 1 --method nlopt:LD_CCSAQ,nlopt:GN_ORIG_DIRECT_L --format "
      "json");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  std::map<std::string, double> s_max;
  for (const auto& m : j["results"]) {
    BOOST_TEST(m["status"] == "ok", m["method"]);
    s_max[m["method"].get<std::string>()] = m["s_max"].get<double>();
  }
  BOOST_TEST(rel_diff(s_max.at("nlopt:LD_CCSAQ"), 1.25) <= 1e-7);
  BOOST_TEST(rel_diff(s_max.at("nlopt:GN_ORIG_DIRECT_L"), 1.25) <= 1e-2);
  const auto refused = run_arcverify("solve --n 5 --tf 5 --phi 1 --c 1 --method nlopt:LN_BOBYQA");
  BOOST_TEST(refused.exit_code == 2);
  BOOST_TEST(refused.out.empty());
  BOOST_TEST(refused.err.find("those that can: GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, LD_MMA, "
                              "LN_COBYLA") != std::string::npos,
             refused.err);
  const auto table = run_arcverify("solve --n 5 --tf 5 --phi 1 --c 1 --method closed_form");
  BOOST_TEST(table.out.find("also, by name (not in all): nlopt:GN_ORIG_DIRECT") !=
             std::string::npos);
}

// The certified reference's interval against independent 50-digit values of lambda2*
// (tests/data/lambda2_reference.csv, written by scripts/reference-lambda2 from two methods that
// agree): lo <= lambda2* <= hi exactly, as rationals, and proved, over the whole documented range
// including its ends; the proof at its boundary: an end moved just past lambda2* is not proved;
// and what the proof makes of the result when one end fails.
#define BOOST_TEST_MODULE reference_interval
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/proof/interval_proof.hpp"
#include "interval_verdict.hpp"
#include "reference_values.hpp"
#include "test_support.hpp"

using namespace arcverify;

namespace {

struct Row {
  Problem problem;
  std::string lambda2;  // lambda2* as a decimal string [rad/s^(n-1)]
};

std::vector<Row> rows() {
  std::vector<Row> out;
  for (const auto& f :
       test::csv_records(ARCVERIFY_SOURCE_DIR "/tests/data/lambda2_reference.csv", "n,", 6)) {
    out.push_back({{std::stoi(f[0]), std::strtod(f[1].c_str(), nullptr),
                    std::strtod(f[2].c_str(), nullptr), std::strtod(f[3].c_str(), nullptr)},
                   f[4]});
  }
  return out;
}

using test::compare;
using test::Decimal;
using test::parse_decimal;

// The nearest doubles strictly below and strictly above the decimal.
std::pair<double, double> neighbours(const Decimal& d, const std::string& text) {
  double below = std::strtod(text.c_str(), nullptr);
  while (compare(d, below) <= 0) below = std::nextafter(below, 0.0);
  double above = below;
  while (compare(d, above) >= 0) above = std::nextafter(above, INFINITY);
  return {below, above};
}

MethodResult certified_run(const Problem& p) {
  const MethodSpec* spec = find_method("certified");
  BOOST_TEST_REQUIRE(spec != nullptr);
  return run_method(*spec, p, {});
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_reference_value_lies_in_the_proved_interval) {
  const auto data = rows();
  BOOST_TEST_REQUIRE(data.size() >= 200u);
  for (const auto& row : data) {
    const Problem& p = row.problem;
    const Decimal truth = parse_decimal(row.lambda2);
    const MethodResult r = certified_run(p);
    BOOST_TEST_CONTEXT(test::describe(p) << ", lambda2* = " << row.lambda2 << ": " << r.message) {
      BOOST_TEST_REQUIRE(r.status == Status::ok);
      BOOST_TEST_REQUIRE(r.lambda2_interval.has_value());
      BOOST_TEST(r.proved.value_or(false));
      const auto [lo, hi] = *r.lambda2_interval;
      BOOST_TEST(compare(truth, lo) >= 0, "lo = " << lo << " lies above lambda2*");
      BOOST_TEST(compare(truth, hi) <= 0, "hi = " << hi << " lies below lambda2*");
      BOOST_TEST((lo <= r.lambda2 && r.lambda2 <= hi), "the estimate lies outside [lo, hi]");
      BOOST_TEST((r.max_accel_at / p.tf >= 0.0 && r.max_accel_at / p.tf <= 1.0));
    }
  }
}

// n = 3 and n = 5000 with kappa at both ends of [1e-150, 1e150]: the data's first rows.
BOOST_AUTO_TEST_CASE(the_ends_of_the_range_are_proved) {
  int corners = 0;
  for (const auto& row : rows()) {
    const Problem& p = row.problem;
    const double k = kappa(p);
    if ((p.n != 3 && p.n != limits::n_max) || (k != limits::kappa_min && k != limits::kappa_max)) {
      continue;
    }
    ++corners;
    const MethodResult r = certified_run(p);
    BOOST_TEST_CONTEXT(test::describe(p) << ": " << r.message) {
      BOOST_TEST_REQUIRE(r.status == Status::ok);
      BOOST_TEST(r.proved.value_or(false));
      const Decimal truth = parse_decimal(row.lambda2);
      BOOST_TEST(compare(truth, r.lambda2_interval->first) >= 0);
      BOOST_TEST(compare(truth, r.lambda2_interval->second) <= 0);
    }
  }
  BOOST_TEST(corners == 4);
}

// Just past lambda2* on either side (the nearest double beyond it) neither end is proved: a
// lower end above lambda2* is not shown feasible, and an upper end below it is shown infeasible
// only after nudges that carry it above lambda2*.
BOOST_AUTO_TEST_CASE(an_end_just_past_the_reference_is_not_proved) {
  const auto data = rows();
  for (std::size_t i = 0; i < data.size(); i += 4) {
    const Problem& p = data[i].problem;
    const Decimal truth = parse_decimal(data[i].lambda2);
    const auto [below, above] = neighbours(truth, data[i].lambda2);
    const MethodResult r = certified_run(p);
    BOOST_TEST_REQUIRE(r.status == Status::ok);
    const double tau = r.max_accel_at / p.tf;
    BOOST_TEST_CONTEXT(test::describe(p) << ", lambda2* = " << data[i].lambda2) {
      const IntervalProof high = prove_interval(p, above, r.lambda2_interval->second, tau);
      BOOST_TEST(!high.lower_feasible);
      const IntervalProof low = prove_interval(p, r.lambda2_interval->first, below, tau);
      BOOST_TEST(low.lower_feasible);
      BOOST_TEST((!low.upper_infeasible || compare(truth, low.upper_lambda2) < 0));
    }
  }
}

// What the proof makes of the result. An interval wholly below lambda2*, its upper end far past
// the proof's nudges (far_rel of lambda2*, billions of ulps), has its lower end proved and its
// upper end not: the result is then not proved, keeps its upper end and says why. (No valid
// input makes the catalogue's own upper end fail, so the proof is handed one here.) And an upper
// end at the nearest double below lambda2*, proved infeasible only after nudges, is reported as
// the nudged end.
BOOST_AUTO_TEST_CASE(a_result_is_proved_only_when_both_ends_are) {
  constexpr double far_rel = 1e-6;
  const auto data = rows();
  int nudged = 0;
  for (std::size_t i = 0; i < data.size(); i += 8) {
    const Problem& p = data[i].problem;
    const MethodResult proved = certified_run(p);
    BOOST_TEST_REQUIRE(proved.proved.value_or(false));
    const double tau = proved.max_accel_at / p.tf;
    const double lo = proved.lambda2_interval->first;
    const double far_below = lo * (1 - far_rel), farther = lo * (1 - 2 * far_rel);
    const IntervalProof half = prove_interval(p, farther, far_below, tau);
    BOOST_TEST_CONTEXT(test::describe(p) << ": " << half.failure) {
      BOOST_TEST_REQUIRE(half.lower_feasible);
      BOOST_TEST_REQUIRE(!half.upper_infeasible);
      MethodResult r = proved;
      r.lambda2_interval = {farther, far_below};
      r.message = "m";
      r.evaluations = 0;
      record_interval_verdict(half, r);
      BOOST_TEST(!r.proved.value_or(true));
      BOOST_TEST(r.lambda2_interval->second == far_below);
      BOOST_TEST(r.message == "m; interval not proved: " + half.failure);
      BOOST_TEST(r.evaluations == half.boxes);
    }
    const auto [below, above] = neighbours(parse_decimal(data[i].lambda2), data[i].lambda2);
    const IntervalProof up = prove_interval(p, lo, below, tau);
    if (!up.upper_infeasible) continue;  // the nudges may not reach past lambda2*: then unproved
    ++nudged;
    MethodResult r = proved;
    r.lambda2_interval = {lo, below};
    record_interval_verdict(up, r);
    BOOST_TEST(r.proved.value_or(false));
    BOOST_TEST(up.upper_lambda2 > below);
    BOOST_TEST(r.lambda2_interval->second == up.upper_lambda2);
  }
  BOOST_TEST(nudged > 0);  // the nudged end was recorded somewhere
}

// The performance and accuracy profiles (reports/profiles/profiles.hpp) against hand-derived
// curves: a method that fails everything is 0 everywhere, one that is always fastest is 1 at tau =
// 1, every curve and band is monotone and inside [0, 1], and a small case set's values by hand.
#define BOOST_TEST_MODULE profiles
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "profiles.hpp"

using namespace arcverify::reports;

namespace {

constexpr double never = std::numeric_limits<double>::infinity();

const ProfileCurve& curve(const std::vector<ProfileCurve>& curves, const std::string& method,
                          const std::string& profile) {
  for (const auto& c : curves) {
    if (c.method == method && c.profile == profile) return c;
  }
  BOOST_FAIL("no " + profile + " curve of " + method);
  return curves.front();
}

// The curve's value at the grid point x (which must be one).
double value_at(const ProfileCurve& c, double x) {
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.x[k] == x) return c.fraction[k];
  }
  BOOST_FAIL("x = " << x << " is not a point of " << c.method << "'s " << c.profile << " curve");
  return NAN;
}

// Seeded random input: `fails` never solves, `fastest` always beats the others.
ProfileInput random_input(std::size_t cases, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> time(1e-3, 1.0), log_error(-17.0, 0.0);
  ProfileInput in;
  in.methods = {"fastest", "other", "fails"};
  in.solved_time.assign(3, std::vector<double>(cases));
  in.error.assign(3, std::vector<double>(cases));
  for (std::size_t p = 0; p < cases; ++p) {
    in.solved_time[0][p] = time(rng) * 1e-3;
    in.solved_time[1][p] = rng() % 4 == 0 ? never : time(rng);
    in.solved_time[2][p] = never;
    for (int m = 0; m < 2; ++m) in.error[m][p] = std::pow(10.0, log_error(rng));
    in.error[2][p] = never;
  }
  return in;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_method_that_fails_every_case_is_zero_everywhere) {
  const auto curves = profiles(random_input(200, 3));
  for (const char* profile : {"performance", "accuracy"}) {
    const auto& c = curve(curves, "fails", profile);
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      BOOST_TEST_INFO(profile << " at x = " << c.x[k]);
      BOOST_TEST(c.fraction[k] == 0.0);
      BOOST_TEST(c.lo[k] == 0.0);
      BOOST_TEST(c.hi[k] == 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_method_always_fastest_is_one_at_tau_one) {
  const auto curves = profiles(random_input(200, 5));
  const auto& fastest = curve(curves, "fastest", "performance");
  BOOST_TEST(fastest.x.front() == 1.0);
  BOOST_TEST(fastest.fraction.front() == 1.0);
  BOOST_TEST(fastest.lo.front() == 1.0);
  // The other never ties it, so it is 0 at tau = 1 and reaches its solved share (3/4 of the
  // draws, within the sample's spread) only at the last point.
  const auto& other = curve(curves, "other", "performance");
  BOOST_TEST(other.fraction.front() == 0.0);
  BOOST_TEST(other.fraction.back() > 0.6);
  BOOST_TEST(other.fraction.back() < 0.9);
}

BOOST_AUTO_TEST_CASE(curves_and_bands_are_monotone_and_inside_zero_one) {
  for (unsigned seed : {1U, 2U, 3U}) {
    const auto curves = profiles(random_input(150, seed));
    BOOST_TEST(curves.size() == 6U);
    for (const auto& c : curves) {
      BOOST_TEST_INFO(c.method << " " << c.profile << " seed " << seed);
      BOOST_TEST(c.fraction.size() == c.x.size());
      BOOST_TEST(c.lo.size() == c.x.size());
      BOOST_TEST(c.hi.size() == c.x.size());
      for (std::size_t k = 0; k < c.x.size(); ++k) {
        BOOST_TEST(c.fraction[k] >= 0.0);
        BOOST_TEST(c.fraction[k] <= 1.0);
        BOOST_TEST(c.lo[k] <= c.hi[k]);
        BOOST_TEST(c.lo[k] >= 0.0);
        BOOST_TEST(c.hi[k] <= 1.0);
        if (k == 0) continue;
        BOOST_TEST(c.x[k] > c.x[k - 1]);
        BOOST_TEST(c.fraction[k] >= c.fraction[k - 1]);
        BOOST_TEST(c.lo[k] >= c.lo[k - 1]);
        BOOST_TEST(c.hi[k] >= c.hi[k - 1]);
      }
    }
  }
}

// Four cases by hand. Times: a = (1, 2, never, 4), b = (2, 1, 3, never); the fastest per case
// (1, 1, 3, 4), so the ratios are a = (1, 2, never, 1) and b = (2, 1, 1, never): each is 2/4 at
// tau = 1 and 3/4 from tau = 2 on. Errors: a = (0, 1e-10, 1e-3, never), b = (1e-15, never, ...).
BOOST_AUTO_TEST_CASE(four_cases_by_hand) {
  ProfileInput in;
  in.methods = {"a", "b"};
  in.solved_time = {{1.0, 2.0, never, 4.0}, {2.0, 1.0, 3.0, never}};
  in.error = {{0.0, 1e-10, 1e-3, never}, {1e-15, never, never, never}};
  const auto curves = profiles(in);
  for (const char* m : {"a", "b"}) {
    const auto& c = curve(curves, m, "performance");
    BOOST_TEST_INFO(m);
    BOOST_TEST(c.x.back() == 2.0);  // the largest finite ratio, and at least 2
    BOOST_TEST(value_at(c, 1.0) == 0.5);
    BOOST_TEST(value_at(c, 2.0) == 0.75);
  }
  const auto& a = curve(curves, "a", "accuracy");
  BOOST_TEST(value_at(a, 1e-16) == 0.25);  // the exact case
  BOOST_TEST(value_at(a, 1.0) == 0.75);
  const auto& b = curve(curves, "b", "accuracy");
  BOOST_TEST(value_at(b, 1e-16) == 0.0);
  BOOST_TEST(value_at(b, 1.0) == 0.25);
  // Between the grid points: a's 1e-10 counts from its first point at or above 1e-10.
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    const double expected = a.x[k] >= 1e-3 ? 0.75 : a.x[k] >= 1e-10 ? 0.5 : 0.25;
    BOOST_TEST_INFO("eps = " << a.x[k]);
    BOOST_TEST(a.fraction[k] == expected);
  }
}

// A resample is the same cases drawn again: a curve that is the same on every case has no
// spread, and the band of a split one holds its value.
BOOST_AUTO_TEST_CASE(the_band_is_a_bootstrap_over_cases) {
  ProfileInput in;
  in.methods = {"half"};
  in.solved_time = {std::vector<double>(400, 1.0)};
  in.error = {std::vector<double>(400, never)};
  for (std::size_t p = 0; p < 400; p += 2) in.error[0][p] = 1e-12;
  const auto curves = profiles(in);
  const auto& perf = curve(curves, "half", "performance");
  BOOST_TEST(perf.lo.front() == 1.0);
  BOOST_TEST(perf.hi.front() == 1.0);
  const auto& acc = curve(curves, "half", "accuracy");
  // At eps = 1, half the cases: the binomial spread of 400 draws, sd = 0.025, so the 95 % band
  // is about 0.45..0.55; well inside 0.40..0.60 and well outside 0.49..0.51.
  BOOST_TEST(acc.fraction.back() == 0.5);
  BOOST_TEST(acc.lo.back() > 0.40);
  BOOST_TEST(acc.lo.back() < 0.49);
  BOOST_TEST(acc.hi.back() > 0.51);
  BOOST_TEST(acc.hi.back() < 0.60);
  // Seeded: the same bands twice; another seed, other bands somewhere.
  const auto input = random_input(200, 4);
  const auto first = profiles(input), again = profiles(input);
  ProfileOptions other;
  other.seed = 2;
  const auto reseeded = profiles(input, other);
  bool same = true, differs = false;
  for (std::size_t c = 0; c < first.size(); ++c) {
    same = same && first[c].lo == again[c].lo && first[c].hi == again[c].hi;
    differs = differs || first[c].lo != reseeded[c].lo || first[c].hi != reseeded[c].hi;
  }
  BOOST_TEST(same);
  BOOST_TEST(differs);
}

BOOST_AUTO_TEST_CASE(profiles_csv_has_every_point) {
  const auto curves = profiles(random_input(50, 9));
  const std::string csv = profiles_csv(curves);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  BOOST_TEST(line == "method,profile,x,fraction,lo,hi");
  std::size_t points = 0, lines = 0;
  for (const auto& c : curves) points += c.x.size();
  while (std::getline(in, line)) ++lines;
  BOOST_TEST(lines == points);
}

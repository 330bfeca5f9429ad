// The solver core against independent truth: the paper's example, hand-derived values, the
// certified reference, and dense sampling of |a(t)|.
#define BOOST_TEST_MODULE solver
#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>

#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/paper_printed.hpp"
#include "arcverify/solver/physical_limit.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "test_support.hpp"

using namespace arcverify;
using test::describe;
using test::rel_diff;

namespace {

// Values given as exact fractions are checked to a few ulps.
constexpr double exact_fraction = 1e-15;
// Dense sampling resolves the maximum of |a|/Phi to about this (relative).
constexpr double sampling_resolution = 1e-6;

double sampled_max_ratio(int n, double k, ScaledCoefficients s, int samples) {
  double best = 0.0;
  for (int i = 0; i <= samples; ++i) {
    best = std::max(best, accel_ratio(n, k, s, static_cast<double>(i) / samples));
  }
  return best;
}

// The two two-term methods' points, named, for the checks they share.
std::array<std::pair<const char*, TwoTermPoint>, 2> two_term_points(const TwoTermPoint& closed,
                                                                    const TwoTermPoint& cert) {
  return {{{"closed_form", closed}, {"certified", cert}}};
}

struct Known {
  int n;
  double tf, phi, c;
  double lambda2, s_max;
  ActiveBound bound;
};

}  // namespace

BOOST_AUTO_TEST_SUITE(paper_example)

// Paper §3: t_f = 5 s, Phi = 1 m/s^2, c = 1 m.
BOOST_AUTO_TEST_CASE(lambda2_and_s_max_for_n_3_4_5) {
  const Known cases[] = {{3, 5, 1, 1, 0.4, 10.0 / 3, ActiveBound::velocity_peak},
                         {4, 5, 1, 1, 1.0 / 15, 25.0 / 12, ActiveBound::end_deceleration},
                         {5, 5, 1, 1, 0.01, 1.25, ActiveBound::end_deceleration}};
  for (const auto& k : cases) {
    const Problem p{k.n, k.tf, k.phi, k.c};
    const CertifiedOptimum cert = certified(p);
    BOOST_TEST(!cert.failure);
    for (const auto& [method, r] : two_term_points(closed_form(p), cert)) {
      BOOST_TEST_CONTEXT(method << " " << describe(p)) {
        BOOST_TEST(rel_diff(r.lambda2, k.lambda2) <= exact_fraction);
        BOOST_TEST(rel_diff(r.s_max, k.s_max) <= exact_fraction);
        BOOST_TEST(rel_diff(r.lambda1, -(k.n - 1.0) / (k.n * k.tf) * k.lambda2) <=
                   4 * exact_fraction);
        BOOST_TEST(r.derived.max_accel.ratio <= 1.0 + tol::closed_form_feasibility);
        BOOST_TEST(std::abs(r.derived.end_velocity) <= 1e-14);
        BOOST_TEST(to_string(r.active_bound) == to_string(k.bound));
      }
    }
    // The printed examples are right at c = 1 (their missing factor c is 1 here).
    const auto printed = paper_printed(p);
    BOOST_REQUIRE(printed.example_s_max.has_value());
    BOOST_TEST(rel_diff(*printed.example_s_max, k.s_max) <= exact_fraction);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(hand_derived)

// Derivations: velocity peak binds when sqrt(kappa) > (n-1) ((n-1)/(n-2))^(n-2); then
// theta2 = sqrt(kappa) ((n-1)/(n-2))^(n-2), else kappa/(n-1); lambda2 = theta2/tf^(n-1),
// s = c theta2 / n.
BOOST_AUTO_TEST_CASE(both_regimes_and_the_switch) {
  const Known cases[] = {
      // n = 3, kappa = 100: theta2 = 10 * 2 = 20 < 50.
      {3, 10, 1, 1, 0.2, 20.0 / 3, ActiveBound::velocity_peak},
      // n = 4, kappa = 400: theta2 = 20 * 9/4 = 45 < 400/3.
      {4, 10, 4, 1, 0.045, 11.25, ActiveBound::velocity_peak},
      // n = 5, kappa = 24: theta2 = 24/4 = 6 < sqrt(24) (4/3)^3.
      {5, 2, 3, 0.5, 0.375, 0.6, ActiveBound::end_deceleration},
      // n = 3 switch, kappa = 16: both bounds are 8.
      {3, 4, 1, 1, 0.5, 8.0 / 3, ActiveBound::both},
      // n = 4 switch, kappa = (27/4)^2: both bounds are 243/16.
      {4, 6.75, 1, 1, 243.0 / 16 / (6.75 * 6.75 * 6.75), 243.0 / 64, ActiveBound::both},
  };
  for (const auto& k : cases) {
    const Problem p{k.n, k.tf, k.phi, k.c};
    for (const auto& [method, r] : two_term_points(closed_form(p), certified(p))) {
      BOOST_TEST_CONTEXT(method << " " << describe(p)) {
        BOOST_TEST(rel_diff(r.lambda2, k.lambda2) <= 4 * exact_fraction);
        BOOST_TEST(rel_diff(r.s_max, k.s_max) <= 4 * exact_fraction);
        BOOST_TEST(to_string(r.active_bound) == to_string(k.bound));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(trajectory_evaluation_matches_the_raw_polynomial) {
  // theta = l1 t^4 + l2 t^3: theta' = 4 l1 t^3 + 3 l2 t^2, theta'' = 12 l1 t^2 + 6 l2 t.
  const Problem p{4, 5, 1, 2};
  const Coefficients k{-0.01, 1.0 / 15};
  const double t = 2.0;
  const auto s = evaluate(p, k, t);
  const double theta = k.lambda1 * 16 + k.lambda2 * 8;
  const double dtheta = 4 * k.lambda1 * 8 + 3 * k.lambda2 * 4;
  const double ddtheta = 12 * k.lambda1 * 4 + 6 * k.lambda2 * 2;
  BOOST_TEST(rel_diff(s.theta, theta) <= 1e-14);
  BOOST_TEST(rel_diff(s.s, 2 * theta) <= 1e-14);
  BOOST_TEST(rel_diff(s.v, 2 * dtheta) <= 1e-14);
  BOOST_TEST(rel_diff(s.a_t, 2 * ddtheta) <= 1e-14);
  BOOST_TEST(rel_diff(s.a_c, 2 * dtheta * dtheta) <= 1e-14);
  BOOST_TEST(rel_diff(s.a, std::hypot(2 * ddtheta, 2 * dtheta * dtheta)) <= 1e-14);
  const auto profile = sample_profile(p, k, 11);
  BOOST_TEST(profile.size() == 11u);
  BOOST_TEST(profile.back().t == 5.0);
  BOOST_TEST(std::abs(profile.back().v) <= 1e-15);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(random_family)

// closed_form against certified: n 3..40, kappa 1e-4..1e8. Size and seed from the command line:
// test_solver -- --count 100000 --seed 7
BOOST_AUTO_TEST_CASE(closed_form_agrees_with_certified) {
  const long long count = test::family_count(400);
  std::mt19937_64 rng(test::family_seed());
  int redraws = 0;
  double worst = 0.0, worst_violation = 0.0, worst_width = 0.0;
  for (long long i = 0; i < count; ++i) {
    const Problem p = test::random_problem(rng, 3, 40, 1e-4, 1e8, &redraws);
    const auto closed = closed_form(p);
    const auto cert = certified(p);
    BOOST_TEST_CONTEXT(describe(p)) {
      BOOST_TEST_REQUIRE(!cert.failure);
      const double e =
          std::max(rel_diff(closed.lambda2, cert.lambda2), rel_diff(closed.s_max, cert.s_max));
      worst = std::max(worst, e);
      BOOST_TEST(e <= tol::closed_form_vs_certified,
                 "closed_form " << closed.s_max << " vs certified " << cert.s_max);
      worst_violation = std::max(worst_violation, closed.derived.max_accel.ratio - 1.0);
      BOOST_TEST(closed.derived.max_accel.ratio <= 1.0 + tol::closed_form_feasibility);
      const auto [lo, hi] = cert.lambda2_interval;
      worst_width = std::max(worst_width, (hi - lo) / hi);
      BOOST_TEST((hi - lo) / hi <= tol::certified_interval_width);
      // The lower end is feasible on the whole interval.
      const auto at_lo = certified_max_accel_ratio(
          p.n, kappa(p), at_rest_at_end(p.n, lo * std::pow(p.tf, p.n - 1)));
      BOOST_TEST(at_lo.ratio + at_lo.error_bound <= 1.0);
      // Where the two bounds differ, both methods name the same one.
      if (closed.active_bound != ActiveBound::both && cert.active_bound != ActiveBound::both) {
        BOOST_TEST(to_string(closed.active_bound) == to_string(cert.active_bound));
      }
    }
  }
  BOOST_TEST_MESSAGE("closed_form vs certified over "
                     << count << " cases (" << redraws << " redraws): worst relative difference "
                     << worst << ", worst violation " << worst_violation << ", widest interval "
                     << worst_width);
}

// Near the switch, where the active bound changes, in a band of 1e-6 relative in kappa.
BOOST_AUTO_TEST_CASE(closed_form_agrees_with_certified_near_the_switch) {
  std::mt19937_64 rng(test::family_seed() + 1);
  std::uniform_real_distribution<double> offset(-1e-6, 1e-6);
  for (int n = 3; n <= 40; ++n) {
    const double k = switch_kappa(n) * (1.0 + offset(rng));
    const Problem p{n, std::sqrt(k), 1.0, 1.0};
    const auto closed = closed_form(p);
    const auto cert = certified(p);
    BOOST_TEST_CONTEXT(describe(p)) {
      BOOST_TEST(rel_diff(closed.s_max, cert.s_max) <= tol::closed_form_vs_certified);
      BOOST_TEST(closed.derived.max_accel.ratio <= 1.0 + tol::closed_form_feasibility);
    }
  }
}

// Equal (n, kappa) must give equal normalized answers, whatever t_f, Phi and c.
BOOST_AUTO_TEST_CASE(equal_kappa_equal_normalized_answers) {
  std::mt19937_64 rng(test::family_seed() + 2);
  for (int i = 0; i < 50; ++i) {
    const Problem a = test::random_problem(rng, 3, 40, 1e-4, 1e8);
    Problem b = a;
    b.tf = a.tf * test::log_uniform(rng, 0.5, 2.0);
    b.c = a.c * test::log_uniform(rng, 0.5, 2.0);
    b.phi = kappa(a) * b.c / (b.tf * b.tf);
    const auto at_a = two_term_points(closed_form(a), certified(a));
    const auto at_b = two_term_points(closed_form(b), certified(b));
    for (std::size_t m = 0; m < at_a.size(); ++m) {
      const TwoTermPoint& ra = at_a[m].second;
      const TwoTermPoint& rb = at_b[m].second;
      const double theta_a = ra.lambda2 * std::pow(a.tf, a.n - 1);
      const double theta_b = rb.lambda2 * std::pow(b.tf, b.n - 1);
      BOOST_TEST_CONTEXT(at_a[m].first << " " << describe(a) << " vs " << describe(b)) {
        BOOST_TEST(rel_diff(theta_a, theta_b) <= 1e-13);
        BOOST_TEST(rel_diff(ra.s_max / a.c, rb.s_max / b.c) <= 1e-13);
      }
    }
  }
}

// The certified maximum of |a|/Phi for arbitrary coefficients (not at rest, either sign)
// against dense sampling: never below the sampled maximum, and no further above it than the
// sampling resolves.
BOOST_AUTO_TEST_CASE(certified_max_against_dense_sampling) {
  const long long count = test::family_count(400) / 4;
  std::mt19937_64 rng(test::family_seed() + 3);
  std::uniform_int_distribution<int> degree(3, 40);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (long long i = 0; i < count; ++i) {
    const int n = degree(rng);
    const double k = test::log_uniform(rng, 1e-4, 1e8);
    const ScaledCoefficients s{unit(rng) * test::log_uniform(rng, 1e-3, 1e3),
                               unit(rng) * test::log_uniform(rng, 1e-3, 1e3)};
    const auto certified_max = certified_max_accel_ratio(n, k, s);
    const double sampled = sampled_max_ratio(n, k, s, 20000);
    BOOST_TEST_CONTEXT("n=" << n << " kappa=" << k << " theta1=" << s.theta1
                            << " theta2=" << s.theta2) {
      BOOST_TEST(sampled <= certified_max.ratio + certified_max.error_bound);
      BOOST_TEST(certified_max.ratio - sampled <= sampling_resolution * certified_max.ratio);
      BOOST_TEST(std::abs(accel_ratio(n, k, s, certified_max.tau) - certified_max.ratio) == 0.0);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(errata)

// No temporary list: the reference would dangle (ASan found one).
const ErratumCheck& find(std::vector<ErratumCheck>&& list, const std::string& id) = delete;
const ErratumCheck& find(const std::vector<ErratumCheck>& list, const std::string& id) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.id == id; });
  BOOST_REQUIRE(it != list.end());
  return *it;
}

BOOST_AUTO_TEST_CASE(each_erratum_detected_where_it_bites) {
  // Paper example, n = 4: Phi/c = 1 hides the power erratum; the sign erratum always bites.
  const auto at_paper = check_errata({4, 5, 1, 1});
  BOOST_TEST(!find(at_paper, "end-condition-power").bites);
  const auto& sign = find(at_paper, "second-term-sign");
  BOOST_TEST(sign.bites);
  BOOST_TEST(rel_diff(sign.printed, -25.0 / 12) <= exact_fraction);
  BOOST_TEST(!find(at_paper, "examples-missing-c").bites);
  BOOST_TEST(find(at_paper, "strict-inequality").bites);

  // Phi = 4, c = 1, n = 4, t_f = 5: printed end bound sqrt(4)/(3*5), corrected 4/(3*5).
  const auto at_phi_4 = check_errata({4, 5, 4, 1});  // held: find returns into it
  const auto& power = find(at_phi_4, "end-condition-power");
  BOOST_TEST(power.bites);
  BOOST_TEST(rel_diff(power.printed, 2.0 / 15) <= exact_fraction);
  BOOST_TEST(rel_diff(power.corrected, 4.0 / 15) <= exact_fraction);

  // c = 2: the printed example gives theta(t_f), half of s(t_f).
  const auto at_c_2 = check_errata({5, 5, 2, 2});
  const auto& missing_c = find(at_c_2, "examples-missing-c");
  BOOST_TEST(missing_c.bites);
  BOOST_TEST(rel_diff(missing_c.printed * 2, missing_c.corrected) <= exact_fraction);

  // The printed general formula gives a negative distance and, with Phi/c != 1, a bound that
  // is wrong by sqrt(Phi/c).
  const Problem p{6, 3, 2, 0.5};
  const auto printed = paper_printed(p);
  const auto corrected = closed_form(p);
  BOOST_TEST(printed.s_max < 0.0);
  BOOST_TEST(printed.lambda2 < 0.0);
  BOOST_TEST(rel_diff(-printed.lambda2, corrected.lambda2) > 1e-3);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(physical_limit)

// A few ulps of the value: the closed form against values computed another way.
constexpr double limit_ulps = 4 * std::numeric_limits<double>::epsilon();
// The quadrature-and-root check below is good to about this.
constexpr double limit_vs_quadrature = 1e-12;

// Independent of the Jacobi functions: the peak speed w_p solves
// integral_0^w_p dw / sqrt(kappa^2 - w^4) = 1/2 (half the time accelerating), and each half
// covers (1/2) asin(w_p^2 / kappa). With w = sqrt(kappa) sin(phi) the integrand is the smooth
// 1 / (sqrt(kappa) sqrt(1 + sin^2 phi)); solved for phi_p in [0, pi/2].
double peak_phi_by_quadrature(double kappa) {
  const auto excess = [kappa](double phi_p) {
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
               [](double phi) { return 1.0 / std::sqrt(1.0 + std::sin(phi) * std::sin(phi)); }, 0.0,
               phi_p, 15, 1e-15) -
           std::sqrt(kappa) / 2;
  };
  std::uintmax_t iterations = 200;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      excess, 0.0, std::acos(-1.0) / 2, boost::math::tools::eps_tolerance<double>(52), iterations);
  return (lo + hi) / 2;
}

double limit_by_quadrature(double kappa) {
  // asin(sin^2) as atan2(sin^2, cos sqrt(1 + sin^2)): asin loses digits next to the switch.
  const double phi_p = peak_phi_by_quadrature(kappa), sin_p = std::sin(phi_p);
  return std::atan2(sin_p * sin_p, std::cos(phi_p) * std::sqrt(1 + sin_p * sin_p));
}

BOOST_AUTO_TEST_CASE(physical_limit_closed_form_values) {
  // kappa = 25, the paper's example: sqrt(25) + pi/2 - varpi (varpi to 21 digits, docs/design.md
  // §2.10).
  BOOST_TEST(rel_diff(physical_limit_normalized(25.0), 3.9487387725027768) <= limit_ulps);
  // kappa = 4 < varpi^2: a 40-digit quadrature (docs/design.md §2.10), 0.96823880251716297...
  BOOST_TEST(rel_diff(physical_limit_normalized(4.0), 0.96823880251716297) <= limit_ulps);
}

BOOST_AUTO_TEST_CASE(below_the_switch_it_agrees_with_quadrature) {
  const double switch_kappa = lemniscate_constant * lemniscate_constant;
  for (double kappa : {1e-3, 0.5, 2.0, 6.0, switch_kappa * (1 - 1e-6)}) {
    BOOST_TEST_CONTEXT("kappa " << kappa) {
      BOOST_TEST(rel_diff(physical_limit_normalized(kappa), limit_by_quadrature(kappa)) <=
                 limit_vs_quadrature);
    }
  }
}

BOOST_AUTO_TEST_CASE(continuous_at_the_switch_and_kappa_over_4_for_small_kappa) {
  const double switch_kappa = lemniscate_constant * lemniscate_constant;
  const double below = physical_limit_normalized(std::nextafter(switch_kappa, 0.0));
  const double above = physical_limit_normalized(switch_kappa);
  // Both sides are pi/2 there; the well-conditioned form keeps the branch below to ulps.
  BOOST_TEST(rel_diff(above, std::acos(-1.0) / 2) <= limit_ulps);
  BOOST_TEST(rel_diff(below, above) <= limit_ulps);
  // Small kappa: w stays small, w' ~ kappa, a triangle of height kappa/2: s/c -> kappa/4, with a
  // relative correction of order kappa^2.
  BOOST_TEST(rel_diff(physical_limit_normalized(1e-6), 0.25e-6) <= 1e-11);
}

// The limit's own trajectory: hand-derived values of w and u at its phase ends, its distance
// against physical_limit_normalized, and |a|/Phi = 1 exactly at every sample, at kappa from
// the domain's ends through the switch.
BOOST_AUTO_TEST_CASE(the_trajectory_is_the_optimum_and_on_the_friction_circle) {
  const double switch_kappa = lemniscate_constant * lemniscate_constant;
  for (double kappa : {1e-150, 1e-3, 4.0, switch_kappa, 25.0, 1e4, 1e150}) {
    BOOST_TEST_CONTEXT("kappa " << kappa) {
      const LimitTrajectory trajectory(kappa);
      const PhysicalLimit limit = arcverify::physical_limit(kappa);
      BOOST_TEST(limit.max_accel.ratio == 1.0);
      BOOST_TEST(limit.max_accel.tau == 0.0);
      BOOST_TEST(limit.cruises == (kappa >= switch_kappa));
      // At rest, full tangential acceleration: w = 0, u = kappa.
      BOOST_TEST(static_cast<double>(trajectory.at(0.0).w) == 0.0);
      BOOST_TEST(rel_diff(static_cast<double>(trajectory.at(0.0).u), kappa) <= limit_ulps);
      BOOST_TEST(std::abs(static_cast<double>(trajectory.at(1.0).w)) <= 1e-15 * std::sqrt(kappa));
      BOOST_TEST(rel_diff(static_cast<double>(trajectory.at(1.0).u), -kappa) <= limit_ulps);
      if (limit.cruises) {
        // Cruise speed sqrt(kappa), reached at varpi / (2 sqrt(kappa)) with u = 0.
        BOOST_TEST(rel_diff(trajectory.accel_end(), lemniscate_constant / (2 * std::sqrt(kappa))) <=
                   limit_ulps);
        const LimitState end = trajectory.at(trajectory.accel_end());
        BOOST_TEST(rel_diff(static_cast<double>(end.w), std::sqrt(kappa)) <= limit_ulps);
        BOOST_TEST(std::abs(static_cast<double>(end.u)) <= 1e-7 * kappa);
      } else if (kappa >= 1e-3) {
        // The peak speed sqrt(kappa) sin(phi_p), phi_p from quadrature (no Jacobi functions).
        const double w_p = std::sqrt(kappa) * std::sin(peak_phi_by_quadrature(kappa));
        BOOST_TEST(rel_diff(static_cast<double>(trajectory.at(0.5).w), w_p) <= limit_vs_quadrature);
      }
      if (kappa >= 1e-3 && kappa <= 1e4) {
        // Its distance is the limit's: the integral of w over the three phases.
        double distance = 0.0;
        const double ends[] = {0.0, trajectory.accel_end(), 1.0 - trajectory.accel_end(), 1.0};
        for (int i = 0; i < 3; ++i) {
          if (ends[i + 1] <= ends[i]) continue;
          distance += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
              [&](double tau) { return static_cast<double>(trajectory.at(tau).w); }, ends[i],
              ends[i + 1], 10, 1e-14);
        }
        BOOST_TEST(rel_diff(distance, limit.distance) <= limit_vs_quadrature);
      }
    }
  }
  BOOST_CHECK_THROW(arcverify::physical_limit(0.0), InvalidInput);
  BOOST_CHECK_THROW(LimitTrajectory(std::nan("")), InvalidInput);
}

// A wrong trajectory shows. Scaled by s (w -> s w, u -> s u), at kappa = 25 (cruising): at rest
// |a|/Phi = s, on the friction circle sqrt(s^2 cn^2 + s^4 sn^4 / 4) / dn^2 <= s^2, in the cruise
// s^2 sqrt(kappa)^2 / kappa = s^2: the maximum is s^2, in the cruise (hand-derived). Scaled by
// just over 1, it is just over 1.
BOOST_AUTO_TEST_CASE(a_scaled_trajectory_exceeds_the_limit_by_the_scale_squared) {
  const double kappa = 25.0;
  const LimitTrajectory trajectory(kappa);
  for (const double s : {1.01, 1.0 + 4 * std::numeric_limits<double>::epsilon()}) {
    const auto scaled = [&](double tau) {
      LimitState state = trajectory.at(tau);
      state.w *= s;
      state.u *= s;
      return state;
    };
    const LimitAccelMax max = limit_max_accel_ratio(scaled, kappa, trajectory.accel_end());
    BOOST_TEST_CONTEXT("scale " << s) {
      BOOST_TEST(rel_diff(max.ratio, s * s) <= limit_ulps);
      BOOST_TEST(max.ratio > 1.0);
      BOOST_TEST(max.tau >= trajectory.accel_end());
      BOOST_TEST(max.tau <= 1.0 - trajectory.accel_end());
    }
  }
  // A cruise 0.1 % too fast: (1.001)^2 in the cruise.
  const auto too_fast = [&](double tau) {
    LimitState state = trajectory.at(tau);
    if (state.u == 0.0L) state.w *= 1.001L;
    return state;
  };
  BOOST_TEST(rel_diff(limit_max_accel_ratio(too_fast, kappa, trajectory.accel_end()).ratio,
                      1.001 * 1.001) <= limit_ulps);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(validation)

BOOST_AUTO_TEST_CASE(bad_input_rejected_naming_the_value) {
  const double nan = std::nan("");
  const double inf = INFINITY;
  for (double bad : {2.0, 3.5, -3.0, nan, inf, 5001.0}) {
    BOOST_CHECK_THROW(checked_degree(bad), InvalidInput);
  }
  BOOST_TEST(checked_degree(3.0) == 3);
  for (double bad : {0.0, -1.0, nan, inf, -inf}) {
    BOOST_CHECK_THROW(validate({4, bad, 1, 1}), InvalidInput);
    BOOST_CHECK_THROW(validate({4, 1, bad, 1}), InvalidInput);
    BOOST_CHECK_THROW(validate({4, 1, 1, bad}), InvalidInput);
  }
  try {
    validate({4, -2.5, 1, 1});
    BOOST_FAIL("negative tf accepted");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()).find("tf") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("-2.5") != std::string::npos);
  }
  // Past double precision: t_f^n overflows, kappa out of range, lambda2 underflows.
  BOOST_CHECK_THROW(validate({200, 1e2, 1, 1}), InvalidInput);
  BOOST_CHECK_THROW(validate({4, 1, 1e200, 1}), InvalidInput);
  BOOST_CHECK_THROW(validate({60, 1e6, 1e-6, 1e6}), InvalidInput);
  BOOST_CHECK_NO_THROW(validate({40, 100, 1, 1}));
  BOOST_CHECK_THROW(closed_form({2, 1, 1, 1}), InvalidInput);
  BOOST_CHECK_THROW(paper_printed({4, -1, 1, 1}), InvalidInput);
  BOOST_CHECK_THROW(certified({4, 1, 1, 0}), InvalidInput);
}

// kappa = phi tf^2 / c wherever the validator takes the problem, though phi tf or phi tf^2
// overflows: 1e300 * 1e20 / 1e200 = 1e120 and 1e305 * 1e10 / 1e200 = 1e115.
// Where the plain expression stays normal, the two agree bit for bit.
BOOST_AUTO_TEST_CASE(kappa_does_not_overflow_where_the_validator_takes_the_problem) {
  const Problem huge{3, 1e10, 1e300, 1e200};
  const Problem wide{3, 1e5, 1e305, 1e200};
  BOOST_CHECK_NO_THROW(validate(huge));
  BOOST_CHECK_NO_THROW(validate(wide));
  BOOST_TEST(rel_diff(kappa(huge), 1e120) <= exact_fraction);
  BOOST_TEST(rel_diff(kappa(wide), 1e115) <= exact_fraction);
  std::mt19937_64 rng(test::family_seed());
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  for (int i = 0; i < 1000; ++i) {
    const Problem p{3, std::pow(10.0, exponent(rng)), std::pow(10.0, exponent(rng)),
                    std::pow(10.0, exponent(rng))};
    const double plain = p.phi * p.tf * p.tf / p.c;
    BOOST_TEST(kappa(p) == plain, describe(p));
  }
  // The case: kappa = 1e120, n = 3: theta2 = min(sqrt(kappa) 2, kappa/2) = 2e60 (the
  // velocity peak), lambda2 = 2e60 / tf^2 = 2e40, s_max = c theta2 / 3.
  const TwoTermPoint point = closed_form(huge);
  BOOST_TEST(rel_diff(point.lambda2, 2e40) <= exact_fraction);
  BOOST_TEST(rel_diff(point.s_max, 1e200 * 2e60 / 3.0) <= exact_fraction);
  BOOST_TEST(to_string(point.active_bound) == to_string(ActiveBound::velocity_peak));
  BOOST_TEST(point.derived.max_accel.ratio <= 1.0 + tol::closed_form_feasibility);
}

BOOST_AUTO_TEST_SUITE_END()

// v(t_f) = c theta'(t_f) = c (n lambda1 t_f^(n-1) + (n-1) lambda2 t_f^(n-2)), away from rest:
// lambda1 = 0, lambda2 = 1, n = 3, t_f = 2, c = 1.5 give 1.5 * 2 * 2 = 6 m/s; with lambda1 =
// -0.25 also, 1.5 * (3 * -0.25 * 4 + 2 * 2) = 1.5 m/s. The distance c (lambda1 t_f^3 + lambda2
// t_f^2) = 1.5 * 4 = 6 m and 1.5 * (-2 + 4) = 3 m.
BOOST_AUTO_TEST_CASE(end_velocity_and_distance_of_coefficients_not_at_rest) {
  const Problem p{3, 2.0, 1.0, 1.5};
  const Derived moving = derive(p, Coefficients{0.0, 1.0});
  BOOST_TEST(rel_diff(moving.end_velocity, 6.0) < 1e-15);
  BOOST_TEST(rel_diff(moving.distance, 6.0) < 1e-15);
  const Derived slower = derive(p, Coefficients{-0.25, 1.0});
  BOOST_TEST(rel_diff(slower.end_velocity, 1.5) < 1e-14);
  BOOST_TEST(rel_diff(slower.distance, 3.0) < 1e-15);
}

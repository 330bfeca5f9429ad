// The certified reference's interval proved in ball arithmetic (docs/design.md §2.5), and the
// proof at its boundary: a lower end moved 1e-10 above the optimum, or an upper end 1e-10 below
// it, is not proved. The general family's bracket proof (docs/design.md §2.9): the dual bound
// against hand-derived values, and the lower end at its boundary, on degree 3 exactly and on the
// independent optimum of every degree 3..10 (tests/data/general_poly_reference.csv).
#define BOOST_TEST_MODULE proof
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "arcverify/proof/bracket_proof.hpp"
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "ball.hpp"
#include "general_reference.hpp"
#include "test_support.hpp"

using namespace arcverify;

namespace {

// Both regimes and the switch, n small and larger, t_f and c away from 1.
std::vector<Problem> cases() {
  std::vector<Problem> out;
  for (int n : {3, 4, 5, 8, 12}) {
    for (double k : {0.5, 50.0, 5000.0, switch_kappa(n)}) out.push_back({n, 2.0, k * 0.5 / 4, 0.5});
  }
  out.push_back({4, 5.0, 1.0, 1.0});  // the paper's example
  return out;
}

IntervalProof prove(const Problem& p, const CertifiedOptimum& r, double lower_factor,
                    double upper_factor) {
  return prove_interval(p, r.lambda2_interval.first * lower_factor,
                        r.lambda2_interval.second * upper_factor, r.derived.max_accel_at / p.tf);
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_certified_interval_is_proved) {
  for (const auto& p : cases()) {
    const CertifiedOptimum r = certified(p);
    BOOST_TEST_REQUIRE(!r.failure);
    const IntervalProof proof = prove(p, r, 1.0, 1.0);
    BOOST_TEST_CONTEXT(test::describe(p)
                       << ": " << proof.failure << " (" << proof.boxes << " pieces)") {
      BOOST_TEST(proof.proved());
      // Proved at most a few ulps above the reported upper end.
      BOOST_TEST(proof.upper_lambda2 >= r.lambda2_interval.second);
      BOOST_TEST(proof.upper_lambda2 <= r.lambda2_interval.second * (1 + 64 * 2.3e-16));
    }
  }
}

BOOST_AUTO_TEST_CASE(an_interval_moved_past_the_optimum_is_not_proved) {
  for (const auto& p : cases()) {
    const CertifiedOptimum r = certified(p);
    BOOST_TEST_CONTEXT(test::describe(p)) {
      // The lower end 1e-10 above the optimum: infeasible somewhere.
      const IntervalProof high = prove(p, r, 1 + 1e-10, 1.0);
      BOOST_TEST(!high.lower_feasible);
      BOOST_TEST(high.failure.find("infeasible at tau") != std::string::npos, high.failure);
      // The upper end 1e-10 below the optimum: feasible, so not an upper bound.
      const IntervalProof low = prove(p, r, 1.0, 1 - 1e-10);
      BOOST_TEST(low.lower_feasible);
      BOOST_TEST(!low.upper_infeasible);
    }
  }
}

// A sampled upper bound just above the optimum (99,999 samples put one 5e-6 from the binding
// tau = 1/2 of n = 3 in the velocity regime): the first lower trial is then infeasible by about
// 1e-11, and only the certified maximum's error bound keeps it from being accepted. The interval
// must still be proved.
BOOST_AUTO_TEST_CASE(a_trial_just_past_the_optimum_is_not_accepted) {
  const Problem p{3, 1.0, 5000.0, 1.0};
  CertifiedOptions options = default_certified_options();
  options.samples = 99999;
  const CertifiedOptimum r = certified(p, options);
  BOOST_TEST_REQUIRE(!r.failure);
  BOOST_TEST(r.rounds >= 2);  // the first trial was cut
  const IntervalProof proof = prove(p, r, 1.0, 1.0);
  BOOST_TEST(proof.proved(), proof.failure);
}

// The upper end binds at a tau of [0, 1]; any other tau proves nothing.
BOOST_AUTO_TEST_CASE(an_upper_tau_outside_the_unit_interval_is_not_proved) {
  const Problem p{4, 5.0, 1.0, 1.0};
  const CertifiedOptimum r = certified(p);
  BOOST_TEST_REQUIRE(!r.failure);
  for (double tau : {-1e-300, std::nextafter(1.0, 2.0), 2.0, std::nan("")}) {
    const IntervalProof proof =
        prove_interval(p, r.lambda2_interval.first, r.lambda2_interval.second * 2, tau);
    BOOST_TEST(!proof.upper_infeasible, tau);
    BOOST_TEST(proof.failure.find("outside [0, 1]") != std::string::npos, proof.failure);
  }
  // Inside, the same doubled upper end is proved at once.
  BOOST_TEST(prove_interval(p, r.lambda2_interval.first, r.lambda2_interval.second * 2,
                            r.derived.max_accel_at / p.tf)
                 .upper_infeasible);
}

namespace {

// One node at tau = 0 of degree 3 (c = U y, r = c_0): there p = 1 and q = 0, so the Lagrangian
// -y + mu ((U / kappa)^2 y^2 - 1) is a parabola with minimum -kappa^2 / (4 mu U^2) - mu at
// y = kappa^2 / (2 mu U^2) and the bound is s <= c U (kappa^2 / (4 mu U^2) + mu) / 6 for every
// y: with the best mu = kappa / (2 U), c kappa / 6, the relaxation's optimum c_0 = kappa.
double one_node_bound(double kappa, double radius, double u, double mu) {
  return radius * u * (kappa * kappa / (4 * mu * u * u) + mu) / 6;
}

DualWitness one_node(double u, double mu, double y, double tau = 0.0) {
  return {u, {tau}, Eigen::VectorXd::Constant(1, mu), Eigen::VectorXd::Constant(1, y)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_dual_bound_of_one_node_is_the_hand_derived_value) {
  // kappa = phi t_f^2 / c = 8, radius c = 0.5; U = 2 and 1.
  const Problem p{3, 2.0, 1.0, 0.5};
  const double kappa = 8.0;
  constexpr double ulps = 8 * 2.3e-16;  // a few roundings of the hand formula in doubles
  for (const double u : {2.0, 1.0}) {
    for (const double mu : {kappa / (2 * u), 0.25, 3.0}) {
      const double argmin = kappa * kappa / (2 * mu * u * u);
      for (const double y : {argmin, 0.5 * argmin, 0.0}) {
        const UpperEndProof up = prove_dual_bound(p, 3, one_node(u, mu, y));
        const double exact = one_node_bound(kappa, p.c, u, mu);
        BOOST_TEST_CONTEXT("U = " << u << ", mu = " << mu << ", y = " << y << ": " << up.failure) {
          BOOST_TEST_REQUIRE(up.proved);
          BOOST_TEST(up.distance >= exact * (1 - ulps));
          BOOST_TEST(up.distance <= exact * (1 + ulps));
        }
      }
    }
  }
  // The best multiplier gives the relaxation's optimum c kappa / 6 = 2/3 (U = 2, mu = 2): the
  // double above 2/3, the bound rounded up.
  const UpperEndProof best = prove_dual_bound(p, 3, one_node(2.0, 2.0, 4.0));
  BOOST_TEST(best.distance > 2.0 / 3.0);
  BOOST_TEST(best.distance <= 2.0 / 3.0 * (1 + ulps));
}

// At tau = 1/2, p = 0: the Lagrangian's quadratic part vanishes and proves nothing; a node
// outside [0, 1], a negative multiplier or a wrong size is no witness.
BOOST_AUTO_TEST_CASE(a_witness_that_proves_nothing_is_refused_with_the_reason) {
  const Problem p{3, 2.0, 1.0, 0.5};
  const UpperEndProof flat = prove_dual_bound(p, 3, one_node(2.0, 1.0, 1.0, 0.5));
  BOOST_TEST(!flat.proved);
  BOOST_TEST(flat.failure.find("not certainly positive definite") != std::string::npos,
             flat.failure);
  BOOST_TEST(std::isinf(flat.distance));
  for (const DualWitness& w :
       {one_node(2.0, 1.0, 1.0, std::nextafter(1.0, 2.0)), one_node(2.0, 1.0, 1.0, -0.25),
        one_node(2.0, -1e-300, 1.0), one_node(0.0, 1.0, 1.0)}) {
    const UpperEndProof up = prove_dual_bound(p, 3, w);
    BOOST_TEST(!up.proved);
    BOOST_TEST(up.failure.find("upper end:") == 0u, up.failure);
  }
  BOOST_TEST(!prove_dual_bound(p, 4, one_node(2.0, 1.0, 1.0)).proved);  // 1 variable, degree 4
}

// Degree 3, r = c_0: h = c_0^2 (1 - 2 tau)^2 + c_0^4 tau^2 (1 - tau)^2, largest at the ends (c_0^2)
// for c_0 <= 16 and at 1/2 (c_0^4 / 256) beyond. At kappa = 6.875 the optimum c_0 = kappa is
// exact: it proves, the next double does not. At kappa = 100 it is 4 sqrt(kappa) = 40.
BOOST_AUTO_TEST_CASE(the_lower_end_proof_at_its_boundary_on_degree_3) {
  const Problem ends{3, 1.0, 6.875, 1.0};
  const auto at = [](double c0) { return Eigen::VectorXd::Constant(1, c0); };
  const LowerEndProof exact = prove_general_feasible(ends, 3, at(6.875));
  BOOST_TEST(exact.feasible, exact.failure);
  BOOST_TEST(exact.distance <= 6.875 / 6);
  BOOST_TEST(exact.distance >= std::nextafter(6.875 / 6, 0.0));
  const LowerEndProof past = prove_general_feasible(ends, 3, at(std::nextafter(6.875, 7.0)));
  BOOST_TEST(!past.feasible);
  BOOST_TEST(past.failure.find("infeasible at tau = 0") != std::string::npos, past.failure);
  const Problem middle{3, 1.0, 100.0, 1.0};
  BOOST_TEST(prove_general_feasible(middle, 3, at(40.0 * (1 - 1e-12))).feasible);
  const LowerEndProof high = prove_general_feasible(middle, 3, at(40.0 * (1 + 1e-12)));
  BOOST_TEST(!high.feasible);
  BOOST_TEST(high.failure.find("infeasible at tau = 0.") != std::string::npos, high.failure);
  BOOST_TEST(!prove_general_feasible(middle, 4, at(1.0)).feasible);  // 1 coefficient, degree 4
}

// The independent optimum of each degree and kappa touches kappa^2 at several taus: scaled by
// 1 - 1e-9 it is proved feasible (its distance below the optimum), by 1 + 1e-9 it is not.
BOOST_AUTO_TEST_CASE(the_lower_end_proof_at_the_boundary_of_every_reference_optimum) {
  constexpr double nudge = 1e-9;
  for (const auto& ref : test::general_references()) {
    const Problem p{ref.degree, 1.0, ref.kappa, 1.0};  // kappa = phi
    BOOST_TEST_CONTEXT("degree " << ref.degree << ", kappa " << ref.kappa) {
      const LowerEndProof inside = prove_general_feasible(p, ref.degree, ref.optimum * (1 - nudge));
      BOOST_TEST(inside.feasible, inside.failure);
      BOOST_TEST(test::compare_decimal(ref.s_over_c, inside.distance) > 0);
      const LowerEndProof outside =
          prove_general_feasible(p, ref.degree, ref.optimum * (1 + nudge));
      BOOST_TEST(!outside.feasible);
      BOOST_TEST(outside.failure.find("infeasible at tau") != std::string::npos, outside.failure);
    }
  }
}

// A ball's ends as doubles are rounded outward on either side of zero: around 1/3 and -1/3
// (not doubles) the upper end is the next double above, the lower the next below. Rounding
// "up" in Arb's sense (away from zero) would put -1/3's upper end below -1/3.
BOOST_AUTO_TEST_CASE(a_balls_ends_as_doubles_round_outward_on_both_sides_of_zero) {
  for (const int sign : {1, -1}) {
    arcverify::detail::Ball third;
    arb_set_si(third.get(), sign);
    arb_div_si(third.get(), third.get(), 3, 128);
    const double nearest = sign / 3.0;  // 1/3 rounds down to a double, -1/3 up
    const double up = sign > 0 ? std::nextafter(nearest, 1.0) : nearest;
    const double down = sign > 0 ? nearest : std::nextafter(nearest, -1.0);
    BOOST_TEST(arcverify::detail::upper_double(third) == up, "sign " << sign);
    BOOST_TEST(arcverify::detail::lower_double(third) == down, "sign " << sign);
  }
}

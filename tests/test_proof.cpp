// The certified reference's interval proved in ball arithmetic (docs/design.md §2.5), and the
// proof at its boundary: a lower end moved 1e-10 above the optimum, or an upper end 1e-10 below
// it, is not proved.
#define BOOST_TEST_MODULE proof
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/closed_form.hpp"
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

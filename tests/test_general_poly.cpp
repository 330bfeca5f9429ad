// The general polynomial family (docs/design.md §2.9) against independent truth: Boost's Legendre
// polynomials, Gauss quadrature of Q, the two-term family embedded in it (its certified maximum
// and the closed form's coefficients), dense sampling of h = P^2 + Q^4, and the independent
// 50-digit optimum of every degree 3..10 at three kappa (tests/data/general_poly_reference.csv)
// inside both methods' proved brackets.
#define BOOST_TEST_MODULE general_poly
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/legendre.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/general_max.hpp"
#include "arcverify/solver/general_poly.hpp"
#include "arcverify/solver/trajectory.hpp"
#include "general_reference.hpp"
#include "test_support.hpp"

using namespace arcverify;
using test::rel_diff;

namespace {

// Sums of a few dozen terms of size ~1: agreement to this, relative to the terms' scale.
constexpr double recurrence_agreement = 1e-12;
// The certified maximum's own relative tolerance (in h; half of it in the ratio), with room.
constexpr double max_agreement = 1e-11;

Eigen::VectorXd random_coefficients(int size, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd c(size);
  for (int k = 0; k < size; ++k) c(k) = normal(rng) / (1.0 + k);
  return c;
}

double bernstein_value(const Eigen::VectorXd& b, double tau) {
  Eigen::VectorXd w = b;
  for (Eigen::Index level = 1; level < w.size(); ++level) {
    for (Eigen::Index i = 0; i + level < w.size(); ++i) w(i) = (1 - tau) * w(i) + tau * w(i + 1);
  }
  return w(0);
}

// The two-term optimum of degree n in the general basis: Q = (n-1) theta2 tau^(n-2) (1 - tau),
// so r = (n-1) theta2 tau^(n-3), fitted at m - 2 Chebyshev points (exact: r is in the space).
Eigen::VectorXd two_term_in_basis(const GeneralBasis& basis, int n, double theta2) {
  const int size = basis.size();
  Eigen::MatrixXd a(size, size);
  Eigen::VectorXd rhs(size), q(size), p(size);
  for (int i = 0; i < size; ++i) {
    const double tau = 0.5 - 0.5 * std::cos(M_PI * (i + 0.5) / size);
    basis.rows(tau, q, p);
    a.row(i) = q.transpose();
    rhs(i) = (n - 1.0) * theta2 * std::pow(tau, n - 2) * (1.0 - tau);
  }
  return a.fullPivLu().solve(rhs);
}

}  // namespace

BOOST_AUTO_TEST_CASE(degrees_outside_3_to_24_are_refused_naming_the_range) {
  for (int m : {2, 25}) {
    try {
      GeneralBasis basis(m);
      BOOST_ERROR("degree " << m << " accepted");
    } catch (const InvalidInput& e) {
      BOOST_TEST(std::string(e.what()).find("must be in [3, 24]") != std::string::npos, e.what());
    }
  }
  BOOST_CHECK_NO_THROW(GeneralBasis(3));
  BOOST_CHECK_NO_THROW(GeneralBasis(24));
}

BOOST_AUTO_TEST_CASE(rows_are_tau_1_minus_tau_times_boost_legendre_and_its_derivative) {
  for (int m : {3, 7, 16, 24}) {
    const GeneralBasis basis(m);
    Eigen::VectorXd q(basis.size()), p(basis.size());
    for (double tau : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      basis.rows(tau, q, p);
      const double x = 2 * tau - 1;
      for (int k = 0; k < basis.size(); ++k) {
        const double l = boost::math::legendre_p(k, x);
        const double dl = boost::math::legendre_p_prime(k, x);
        BOOST_TEST(std::abs(q(k) - tau * (1 - tau) * l) <= recurrence_agreement);
        BOOST_TEST(std::abs(p(k) - ((1 - 2 * tau) * l + 2 * tau * (1 - tau) * dl)) <=
                   recurrence_agreement * (1 + k * k));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(distance_is_gauss_quadrature_of_q) {
  std::mt19937_64 rng(3);
  for (int m : {3, 4, 5, 12, 24}) {
    const GeneralBasis basis(m);
    const Eigen::VectorXd c = random_coefficients(basis.size(), rng);
    // 20 points integrate degree 39 exactly; Q has degree m <= 24.
    const double quadrature = boost::math::quadrature::gauss<double, 20>::integrate(
        [&](double tau) { return basis.q_at(c, tau); }, 0.0, 1.0);
    BOOST_TEST(std::abs(basis.distance(c) - quadrature) <= recurrence_agreement, "m = " << m);
  }
}

BOOST_AUTO_TEST_CASE(bernstein_forms_evaluate_to_q_and_p_within_their_error_bound) {
  std::mt19937_64 rng(5);
  for (int m : {3, 6, 11, 24}) {
    const GeneralBasis basis(m);
    const Eigen::VectorXd c = random_coefficients(basis.size(), rng);
    const BernsteinForm b = basis.bernstein(c);
    BOOST_TEST(b.q(0) == 0.0);
    BOOST_TEST(b.q(b.q.size() - 1) == 0.0);
    for (double tau : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      BOOST_TEST(std::abs(bernstein_value(b.q, tau) - basis.q_at(c, tau)) <=
                 recurrence_agreement * (1 + b.q.cwiseAbs().maxCoeff()));
      BOOST_TEST(std::abs(bernstein_value(b.p, tau) - basis.p_at(c, tau)) <=
                 recurrence_agreement * (1 + b.p.cwiseAbs().maxCoeff()));
    }
  }
}

BOOST_AUTO_TEST_CASE(certified_max_brackets_dense_sampling_of_h) {
  std::mt19937_64 rng(11);
  for (int m : {3, 5, 8, 13, 24}) {
    for (double kappa : {0.05, 1.0, 25.0, 1e4}) {
      const GeneralBasis basis(m);
      const Eigen::VectorXd c = random_coefficients(basis.size(), rng) * std::sqrt(kappa);
      const GeneralMax max = certified_general_max(basis, c, kappa);
      double sampled = 0.0;
      for (int i = 0; i <= 20000; ++i) {
        const double tau = i / 20000.0;
        const double pv = basis.p_at(c, tau), qv = basis.q_at(c, tau);
        sampled = std::max(sampled, std::sqrt(pv * pv + qv * qv * qv * qv) / kappa);
      }
      BOOST_TEST_CONTEXT("m = " << m << ", kappa = " << kappa) {
        BOOST_TEST(sampled <= max.upper_ratio);
        BOOST_TEST(max.ratio <= max.upper_ratio);
        // Past m ~ 13 the Legendre-to-Bernstein cancellation bounds the bracket (general_max.hpp).
        BOOST_TEST(max.upper_ratio - max.ratio <= (m <= 13 ? max_agreement : 1e-7) * max.ratio);
        BOOST_TEST(max.ratio >= sampled * (1 - 1e-6));  // sampling resolves about this
        const double s = feasibility_scale(max);
        BOOST_TEST(certified_general_max(basis, s * c, kappa).upper_ratio <= 1.0);
      }
    }
  }
}

// The family contains the two-term family: the closed form's optimum, put in the basis, has
// the two-term distance, the two-term certified maximum (1: the optimum is active) and the
// closed form's coefficients.
BOOST_AUTO_TEST_CASE(the_two_term_optimum_embedded_keeps_its_distance_max_and_coefficients) {
  for (int n : {3, 4, 5, 8, 12}) {
    for (double kappa : {0.1, 25.0, 1e3, 1e5}) {
      const Problem problem{n, 2.0, kappa / 4.0, 1.0};  // kappa = phi tf^2 / c
      const TwoTermPoint closed = closed_form(problem);
      const ScaledCoefficients theta = scale(problem, {closed.lambda1, closed.lambda2});
      for (int m : {n, n + 3}) {
        const GeneralBasis basis(m);
        const Eigen::VectorXd c = two_term_in_basis(basis, n, theta.theta2);
        const GeneralMax max = certified_general_max(basis, c, kappa);
        const AccelMax two_term = certified_max_accel_ratio(n, kappa, theta);
        BOOST_TEST_CONTEXT("n = " << n << ", m = " << m << ", kappa = " << kappa) {
          BOOST_TEST(rel_diff(basis.distance(c), closed.s_max / problem.c) <= 1e-11);
          BOOST_TEST(std::abs(max.ratio - two_term.ratio) <= max_agreement);
          BOOST_TEST(max.upper_ratio >= two_term.ratio - two_term.error_bound);
          const Eigen::VectorXd lambda = basis.physical_coefficients(c, problem.tf);
          // The monomial conversion is ill-conditioned (general_poly.hpp): looser past m = 12.
          const double monomial = m <= 12 ? 1e-9 : 1e-6;
          BOOST_TEST(rel_diff(lambda(n - 2), closed.lambda1) <= monomial);
          BOOST_TEST(rel_diff(lambda(n - 3), closed.lambda2) <= monomial);
          for (int k = 0; k < lambda.size(); ++k) {
            if (k != n - 2 && k != n - 3) {
              BOOST_TEST(std::abs(lambda(k) * std::pow(problem.tf, k + 2)) <=
                         monomial * std::abs(theta.theta2));
            }
          }
        }
      }
    }
  }
}

// lower <= s* <= upper exactly (the 50-digit decimal against the doubles, as integers), both ends
// proved, for both general methods; the reference covers kappa small (P binds), near the
// lemniscate constant's square and large, and degrees 3..10 (the default grid's n).
BOOST_AUTO_TEST_CASE(every_reference_optimum_lies_in_both_proved_brackets) {
  const auto refs = test::general_references();
  BOOST_TEST_REQUIRE(refs.size() >= 24u);
  for (const auto& ref : refs) {
    const Problem p{ref.degree, 1.0, ref.kappa, 1.0};  // kappa = phi, s = s/c; degree = n
    for (const char* method : {"general_poly", "general_poly_slsqp"}) {
      const MethodResult r = run_method(*find_method(method), p, {});
      BOOST_TEST_CONTEXT(method << ", degree " << ref.degree << ", kappa " << ref.kappa << ": "
                                << r.message) {
        BOOST_TEST_REQUIRE(r.status == Status::ok);
        BOOST_TEST_REQUIRE(r.s_bracket.has_value());
        BOOST_TEST(r.proved.value_or(false));
        BOOST_TEST(test::compare_decimal(ref.s_over_c, r.s_bracket->first) >= 0);
        BOOST_TEST(test::compare_decimal(ref.s_over_c, r.s_bracket->second) <= 0);
        BOOST_TEST(r.s_max == r.s_bracket->first);
      }
    }
  }
}

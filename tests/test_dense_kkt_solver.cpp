// The dense KKT solver behind Ipopt's MA27 interface (verify/methods/src/dense_kkt_solver.hpp),
// against Eigen: solutions of symmetric indefinite systems given as MA27 triplets (1-based,
// either triangle, repeats summed), the number of negative eigenvalues, and MA27's error codes
// at their boundaries.
#define BOOST_TEST_MODULE dense_kkt_solver
#include <Eigen/Dense>
#include <IpOptionsList.hpp>
#include <boost/test/unit_test.hpp>
#include <random>
#include <vector>

#include "dense_kkt_solver.hpp"  // internal: verify/methods/src

namespace ma27 = arcverify::detail::dense_ma27;
using arcverify::detail::choose_kkt_solver;
using arcverify::detail::dense_kkt_max_dimension;

namespace {

struct Triplets {
  int n = 0;
  std::vector<int> irn, icn;
  std::vector<double> values;
  void add(int row, int column, double value) {  // 0-based; stored 1-based
    irn.push_back(row + 1);
    icn.push_back(column + 1);
    values.push_back(value);
  }
};

// The lower triangle of m as triplets, every entry in a random triangle and every third one
// split into two repeats.
Triplets triplets_of(const Eigen::MatrixXd& m, std::mt19937& rng) {
  Triplets t;
  t.n = static_cast<int>(m.rows());
  for (int j = 0; j < t.n; ++j) {
    for (int i = j; i < t.n; ++i) {
      if (m(i, j) == 0.0) continue;
      const bool upper = rng() % 2 == 1;
      if ((i + j) % 3 == 0) {
        t.add(upper ? j : i, upper ? i : j, 0.25 * m(i, j));
        t.add(i, j, 0.75 * m(i, j));
      } else {
        t.add(upper ? j : i, upper ? i : j, m(i, j));
      }
    }
  }
  return t;
}

struct Factored {
  int iflag = 0, ierror = 0, negative = -1;
  std::vector<double> a;
  std::vector<int> iw;
};

// MA27's calls as Ipopt makes them: analyse, workspace as recommended (times the shares, 1 for
// exactly enough), then factorize.
Factored factor(Triplets t, double real_share = 1.0, double integer_share = 1.0) {
  int n = t.n, nz = static_cast<int>(t.values.size()), nsteps = 0, iflag = 0, maxfrt = 0;
  int icntl[30], info[20];
  double cntl[5], ops = 0;
  ma27::initialize(icntl, cntl);
  const auto size = static_cast<std::size_t>(n);
  std::vector<int> ikeep(3 * size), iw1(2 * size),
      iw_analyse(2 * static_cast<std::size_t>(nz) + 3 * size + 1);
  int liw = static_cast<int>(iw_analyse.size());
  ma27::analyse(&n, &nz, t.irn.data(), t.icn.data(), iw_analyse.data(), &liw, ikeep.data(),
                iw1.data(), &nsteps, &iflag, icntl, cntl, info, &ops);
  Factored f;
  f.iflag = info[0];
  if (f.iflag != 0) return f;
  int la = std::max(nz, static_cast<int>(real_share * info[4]));
  liw = static_cast<int>(integer_share * info[5]);
  f.a.assign(static_cast<std::size_t>(la), 0.0);
  std::copy(t.values.begin(), t.values.end(), f.a.begin());
  f.iw.assign(static_cast<std::size_t>(std::max(liw, 1)), 0);
  ma27::factorize(&n, &nz, t.irn.data(), t.icn.data(), f.a.data(), &la, f.iw.data(), &liw,
                  ikeep.data(), &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
  f.iflag = info[0];
  f.ierror = info[1];
  f.negative = info[14];
  return f;
}

Eigen::VectorXd solve(Factored& f, int n, Eigen::VectorXd rhs) {
  int la = static_cast<int>(f.a.size()), liw = static_cast<int>(f.iw.size()), maxfrt = 1,
      nsteps = 1;
  int icntl[30], iw1[1];
  double cntl[5], w[1];
  ma27::solve(&n, f.a.data(), &la, f.iw.data(), &liw, w, &maxfrt, rhs.data(), iw1, &nsteps, icntl,
              cntl);
  return rhs;
}

// A KKT-shaped symmetric matrix with a known inertia: Q diag(lambda) Q^T, lambda of both signs.
Eigen::MatrixXd with_eigenvalues(const Eigen::VectorXd& lambda, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(lambda.size(), lambda.size());
  for (Eigen::Index i = 0; i < g.size(); ++i) g.data()[i] = normal(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
  return q * lambda.asDiagonal() * q.transpose();
}

}  // namespace

BOOST_AUTO_TEST_CASE(it_solves_indefinite_systems_and_counts_their_negative_eigenvalues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> magnitude(0.1, 10.0);
  for (const int n : {1, 2, 5, 20, 60, 160}) {
    for (const int negatives : {0, 1, n / 2, n}) {
      Eigen::VectorXd lambda(n);
      for (int i = 0; i < n; ++i) lambda(i) = (i < negatives ? -1 : 1) * magnitude(rng);
      const Eigen::MatrixXd m = with_eigenvalues(lambda, rng);
      Factored f = factor(triplets_of(m, rng));
      BOOST_TEST_CONTEXT("n " << n << ", negative " << negatives) {
        BOOST_TEST_REQUIRE(f.iflag == 0);
        BOOST_TEST(f.negative == negatives);
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
        const Eigen::VectorXd x = solve(f, n, b);
        // Backward stable: the residual is rounding of |m| |x| (condition number <= 100 here).
        BOOST_TEST((m * x - b).norm() <= 1e-12 * m.norm() * x.norm());
      }
    }
  }
}

// A zero diagonal forces the 2 x 2 pivots of a KKT matrix ([0 1; 1 0] has one negative
// eigenvalue), and the saddle point [H J^T; J 0] with H > 0 has as many as J has rows.
BOOST_AUTO_TEST_CASE(two_by_two_pivots_count_right) {
  std::mt19937 rng(3);
  Eigen::MatrixXd swap(2, 2);
  swap << 0, 1, 1, 0;
  BOOST_TEST(factor(triplets_of(swap, rng)).negative == 1);
  const int variables = 4, constraints = 3;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(variables + constraints, variables + constraints);
  kkt.topLeftCorner(variables, variables) = Eigen::MatrixXd::Identity(variables, variables) * 2;
  Eigen::MatrixXd j = Eigen::MatrixXd::Random(constraints, variables);
  kkt.bottomLeftCorner(constraints, variables) = j;
  kkt.topRightCorner(variables, constraints) = j.transpose();
  Factored f = factor(triplets_of(kkt, rng));
  BOOST_TEST_REQUIRE(f.iflag == 0);
  BOOST_TEST(f.negative == constraints);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(variables + constraints);
  BOOST_TEST((kkt * solve(f, variables + constraints, b) - b).norm() <= 1e-13);
}

BOOST_AUTO_TEST_CASE(a_singular_matrix_is_iflag_3_and_a_regular_one_next_to_it_is_not) {
  std::mt19937 rng(5);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 3);
  m(0, 0) = 1.0;
  m(1, 1) = -2.0;  // row 3 all zero: rank 2
  BOOST_TEST(factor(triplets_of(m, rng)).iflag == 3);
  m(2, 2) = 1e-300;  // tiny, not zero: MA27's default pivot threshold is zero too
  const Factored f = factor(triplets_of(m, rng));
  BOOST_TEST(f.iflag == 0);
  BOOST_TEST(f.negative == 1);
}

// Exactly the recommended workspace is enough; one real or one integer less is -4 or -3 with
// the size needed, which Ipopt allocates before it calls again.
BOOST_AUTO_TEST_CASE(workspace_one_short_is_minus_4_or_minus_3_with_the_size_needed) {
  std::mt19937 rng(11);
  const int n = 12;
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(n, -3.0, 4.0);
  lambda(6) = 0.5;
  const Triplets t = triplets_of(with_eigenvalues(lambda, rng), rng);
  BOOST_TEST(factor(t).iflag == 0);
  const double short_reals = 1.0 - 0.5 / (n * n + 64.0 * n);
  const Factored reals = factor(t, short_reals);
  BOOST_TEST(reals.iflag == -4);
  BOOST_TEST(reals.ierror == n * n + 64 * n);
  const Factored integers = factor(t, 1.0, 1.0 - 0.5 / n);
  BOOST_TEST(integers.iflag == -3);
  BOOST_TEST(integers.ierror == n);
}

BOOST_AUTO_TEST_CASE(an_index_out_of_range_is_iflag_1) {
  Triplets t;
  t.n = 2;
  t.add(0, 0, 1.0);
  t.add(1, 1, 1.0);
  BOOST_TEST(factor(t).iflag == 0);
  t.irn.push_back(3);  // row 3 of 2
  t.icn.push_back(1);
  t.values.push_back(1.0);
  BOOST_TEST(factor(t).iflag == 1);
}

// Up to dense_kkt_max_dimension the dense solver, past it MUMPS; the scaling none either way.
BOOST_AUTO_TEST_CASE(the_solver_is_dense_up_to_its_dimension_and_mumps_past_it) {
  Ipopt::OptionsList options;  // not an application's: Ipopt leaks one it destroys (LSan)
  std::string solver, scaling;
  choose_kkt_solver(options, dense_kkt_max_dimension);
  options.GetStringValue("linear_solver", solver, "");
  options.GetStringValue("linear_system_scaling", scaling, "");
  BOOST_TEST(solver == "ma27");
  BOOST_TEST(scaling == "none");
  choose_kkt_solver(options, dense_kkt_max_dimension + 1);
  options.GetStringValue("linear_solver", solver, "");
  BOOST_TEST(solver == "mumps");
}

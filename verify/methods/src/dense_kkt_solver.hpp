#pragma once
// Internal: a dense symmetric indefinite solver for Ipopt's small KKT systems, behind the MA27
// interface of Ipopt's HSL loader.
//
// The two-variable problem's KKT matrix has 20 to 60 rows. MUMPS 5.5 factors it quickly but
// pays far more around each call: it computes its save/restore memory estimate after every
// analysis, factorization and solve (a Fortran SELECT CASE over the names of its structure's
// components, with no option to stop; docs/performance.md has what it costs).
// Debian's Ipopt 3.11 is built with the HSL loader, whose LSL_setMA27 takes MA27's four
// routines from the caller; these are LAPACK's Bunch-Kaufman factorization (dsytrf, dsytrs) of
// the whole matrix, with MA27's contract as Ipopt's Ma27TSolverInterface uses it: triplets with
// 1-based indices and repeats summed, the factor kept in A and the pivots in IW, the number of
// negative eigenvalues in INFO(15) (exact: Sylvester's law on the block-diagonal D), IFLAG 3 for
// a singular matrix, -3 and -4 for workspace too small (Ipopt enlarges it and calls again).
#include <IpOptionsList.hpp>

#include <string_view>

namespace arcverify::detail {

// The dimension of Ipopt's augmented system: the variables, the equalities, and each
// inequality twice (its row and its slack).
constexpr int kkt_dimension(int variables, int equalities, int inequalities) {
  return variables + equalities + 2 * inequalities;
}
// The largest dimension given to the dense solver; above it a solve keeps MUMPS. The
// factorization costs dim^3 / 3 flops (netlib BLAS, unblocked): dense wins at small dimensions
// and loses past about this one (bench_methods' general_poly at degrees 7 and 10;
// docs/performance.md).
inline constexpr int dense_kkt_max_dimension = 160;

// The values of a method's option linear_solver: "auto" (the dense solver up to
// dense_kkt_max_dimension, MUMPS above) or "mumps" (always).
inline const char* const kkt_solver_choices[] = {"auto", "mumps"};

// Sets the solver of one solve: the dense one (registered with Ipopt's loader on first use) when
// `choice` is "auto" and `dimension` <= dense_kkt_max_dimension, MUMPS otherwise; and no
// linear system scaling (Ipopt's default with MUMPS; the loader has no MC19 for MA27).
void choose_kkt_solver(Ipopt::OptionsList& options, int dimension,
                       std::string_view choice = "auto");

// The dense routines themselves, for the tests: MA27's interface.
namespace dense_ma27 {
using ipfint = int;
void analyse(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* iw, ipfint* liw,
             ipfint* ikeep, ipfint* iw1, ipfint* nsteps, ipfint* iflag, ipfint* icntl, double* cntl,
             ipfint* info, double* ops);
void factorize(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
               ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint* nsteps, ipfint* maxfrt, ipfint* iw1,
               ipfint* icntl, double* cntl, ipfint* info);
void solve(ipfint* n, double* a, ipfint* la, ipfint* iw, ipfint* liw, double* w, ipfint* maxfrt,
           double* rhs, ipfint* iw1, ipfint* nsteps, ipfint* icntl, double* cntl);
void initialize(ipfint* icntl, double* cntl);
}  // namespace dense_ma27

}  // namespace arcverify::detail

#include "dense_kkt_solver.hpp"

#include <HSLLoader.h>

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <vector>

extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info);
}

namespace arcverify::detail {
namespace dense_ma27 {
namespace {

// INFO entries (MA27's 1-based numbering) that Ipopt reads.
constexpr int iflag = 0, ierror = 1, nrlnec = 4, nirnec = 5, negative_eigenvalues = 14;

// A on entry to factorize holds Ipopt's nz values (it refills them before every
// factorization); on return the n x n factor, column-major, then dsytrf's workspace. The pivots
// go to IW. MA27CD is given A and IW, not nz, so the factor starts at A(1).
constexpr std::ptrdiff_t workspace_per_row = 64;
std::ptrdiff_t reals_needed(int n, int nz) {
  return std::max<std::ptrdiff_t>(nz, std::ptrdiff_t{n} * n + workspace_per_row * n);
}

// The number of negative eigenvalues of the block-diagonal D of a Bunch-Kaufman factor.
int negative_count(int n, const double* factor, const int* pivots) {
  int negative = 0;
  for (int k = 0; k < n; ++k) {
    const double d = factor[std::ptrdiff_t{k} * n + k];
    if (pivots[k] > 0) {
      negative += d < 0;
      continue;
    }
    // A 2 x 2 block in rows k, k + 1 (lower: both pivots negative, the off-diagonal below d).
    const double off = factor[std::ptrdiff_t{k} * n + k + 1];
    const double e = factor[std::ptrdiff_t{k + 1} * n + k + 1];
    const double det = d * e - off * off;
    negative += det < 0 ? 1 : (d + e < 0 ? 2 : 0);
    ++k;
  }
  return negative;
}

}  // namespace

void initialize(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
}

void analyse(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint*, ipfint*, ipfint*,
             ipfint*, ipfint* nsteps, ipfint*, ipfint*, double*, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  for (int k = 0; k < *nz; ++k) {
    if (irn[k] < 1 || irn[k] > *n || icn[k] < 1 || icn[k] > *n) {
      info[iflag] = 1;  // MA27: an index out of range
      info[ierror] = k + 1;
      return;
    }
  }
  info[nrlnec] = static_cast<ipfint>(reals_needed(*n, *nz));
  info[nirnec] = *n;  // the pivots
  *nsteps = 1;
  *ops = static_cast<double>(*n) * *n * *n / 3.0;
}

void factorize(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
               ipfint* iw, ipfint* liw, ipfint*, ipfint*, ipfint* maxfrt, ipfint*, ipfint*, double*,
               ipfint* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = 1;  // Ipopt allocates MA27CD's W of this size; the dense solve needs none
  if (*liw < *n) {
    info[iflag] = -3;
    info[ierror] = *n;
    return;
  }
  if (*la < reals_needed(*n, *nz)) {
    info[iflag] = -4;
    info[ierror] = static_cast<ipfint>(reals_needed(*n, *nz));
    return;
  }
  // The values are read before the factor overwrites them: through a scratch matrix.
  thread_local std::vector<double> dense;
  dense.assign(static_cast<std::size_t>(*n) * static_cast<std::size_t>(*n), 0.0);
  for (int k = 0; k < *nz; ++k) {  // the lower triangle; repeats add up, as in MA27
    const int row = std::max(irn[k], icn[k]) - 1, column = std::min(irn[k], icn[k]) - 1;
    dense[static_cast<std::size_t>(column) * *n + row] += a[k];
  }
  double* factor = a;
  std::copy(dense.begin(), dense.end(), factor);
  const int lwork = static_cast<int>(workspace_per_row * *n);
  int lapack_info = 0;
  dsytrf_("L", n, factor, n, iw, factor + std::ptrdiff_t{*n} * *n, &lwork, &lapack_info);
  if (lapack_info > 0) {
    info[iflag] = 3;  // MA27: singular (rank deficient); Ipopt perturbs and factors again
    info[ierror] = lapack_info - 1;
    return;
  }
  if (lapack_info < 0) {
    info[iflag] = -1;
    return;
  }
  info[negative_eigenvalues] = negative_count(*n, factor, iw);
}

void solve(ipfint* n, double* a, ipfint*, ipfint* iw, ipfint*, double*, ipfint*, double* rhs,
           ipfint*, ipfint*, ipfint*, double*) {
  const int one = 1;
  int lapack_info = 0;
  dsytrs_("L", n, &one, a, n, iw, rhs, n, &lapack_info);  // cannot fail on factorize's output
}

}  // namespace dense_ma27

void choose_kkt_solver(Ipopt::OptionsList& options, int dimension, std::string_view choice) {
  if (choice != "auto" || dimension > dense_kkt_max_dimension) {
    options.SetStringValue("linear_solver", "mumps");
    options.SetStringValue("linear_system_scaling", "none");
    return;
  }
  static std::once_flag registered;
  std::call_once(registered, [] {
    LSL_setMA27(dense_ma27::analyse, dense_ma27::factorize, dense_ma27::solve,
                dense_ma27::initialize);
  });
  options.SetStringValue("linear_solver", "ma27");
  options.SetStringValue("linear_system_scaling", "none");
}

}  // namespace arcverify::detail

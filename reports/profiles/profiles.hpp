#pragma once
// Performance and accuracy profiles of the methods judged against the reference (optimizers,
// their variants, candidates), the field's way of comparing solvers over a test set (Dolan and
// Moré 2002; docs/design.md §4.6):
//   performance  rho_s(tau) = share of cases that s solves (status ok, no flag) in a time
//                <= tau x the fastest method's time on that case; a failure counts as never;
//   accuracy     share of cases whose ok result has a relative s_max error <= eps.
// Each curve has a bootstrap band over cases: the cases are resampled with replacement (the same
// resamples for every method, so the bands of two methods are comparable) and the band is the
// central `confidence` share of the resampled curves at each x.
#include <cstdint>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::reports {

// Per method, per case: what the profiles need of one result.
struct ProfileInput {
  std::vector<std::string> methods;
  std::vector<std::vector<double>> solved_time;  // [method][case]: wall time [s], or +inf
  std::vector<std::vector<double>> error;        // [method][case]: s_max rel. error, or +inf
  std::size_t cases() const { return methods.empty() ? 0 : error.front().size(); }
};

struct ProfileOptions {
  int resamples = 1000;         // bootstrap resamples of the cases
  std::uint64_t seed = 1;       // of the resampling, so that a report is reproducible
  double confidence = 0.95;     // the band's central share
  int performance_points = 64;  // tau from 1 to the largest finite ratio, log-spaced
  int accuracy_points = 65;     // eps from 1e-16 to 1, log-spaced (four a decade)
};

struct ProfileCurve {
  std::string method;
  std::string profile;           // "performance" or "accuracy"
  std::vector<double> x;         // tau [-] or eps [-], increasing
  std::vector<double> fraction;  // of the run's cases, in [0, 1]
  std::vector<double> lo, hi;    // the bootstrap band
};

// The rows of the methods profiled (role optimizer, or an external candidate), each case of the
// comparison once; a method without a result on a case fails it.
ProfileInput profile_input(const Comparison& comparison);

// Both profiles of every method of `input`: performance curves first, in the input's order.
std::vector<ProfileCurve> profiles(const ProfileInput& input, const ProfileOptions& options = {});

// profiles.csv: method, profile, x, fraction, lo, hi (one line per point, doubles round-trip).
std::string profiles_csv(const std::vector<ProfileCurve>& curves);

}  // namespace arcverify::reports

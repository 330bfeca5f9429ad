#include "arcverify/solver/physical_limit.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "arcverify/solver/problem.hpp"

namespace arcverify {
namespace {

void check_kappa(double kappa) {
  if (!(kappa >= limits::kappa_min && kappa <= limits::kappa_max)) {
    throw InvalidInput("physical limit: kappa " + std::to_string(kappa) + " must be in [" +
                       std::to_string(limits::kappa_min) + ", " +
                       std::to_string(limits::kappa_max) + "]");
  }
}

// The friction circle from rest, at normalized time tau of the acceleration phase.
LimitState accelerating(long double kappa, long double tau) {
  long double cn = 0.0L, boost_dn = 0.0L;
  const long double sn =
      boost::math::jacobi_elliptic(boost::math::constants::one_div_root_two<long double>(),
                                   std::sqrt(2.0L * kappa) * tau, &cn, &boost_dn);
  // dn from its definition, dn^2 = 1 - k^2 sn^2 (well-conditioned: dn in [1/sqrt(2), 1]): Boost's
  // own dn is inexact near v = K (wrong in long double), where the trajectory reaches sqrt(kappa).
  const long double dn = std::sqrt(1.0L - sn * sn / 2);
  // w = sqrt(kappa) sd / sqrt(2), w' = sqrt(kappa) sqrt(2 kappa) (cn / dn^2) / sqrt(2).
  return {std::sqrt(kappa) * sn / (dn * boost::math::constants::root_two<long double>()),
          kappa * cn / (dn * dn)};
}

}  // namespace

double physical_limit_normalized(double kappa) {
  constexpr double varpi = lemniscate_constant;
  if (kappa >= varpi * varpi) {
    return std::sqrt(kappa) + boost::math::constants::half_pi<double>() - varpi;
  }
  // w_p = sqrt(kappa) sl(sqrt(kappa)/2), sl(y) = sd(sqrt(2) y; 1/sqrt(2)) / sqrt(2), so
  // w_p^2 / kappa = sd(u)^2 / 2 with u = sqrt(kappa / 2). With k^2 = 1/2, dn^2 = 1 - sn^2/2, so
  // 1 - (sd^2/2)^2 = cn^2 / dn^4 and asin(sd^2/2) = atan2(sn^2/2, cn).
  double cn = 0.0, dn = 0.0;
  const double sn = boost::math::jacobi_elliptic(boost::math::constants::one_div_root_two<double>(),
                                                 std::sqrt(kappa / 2), &cn, &dn);
  return std::atan2(sn * sn / 2, cn);
}

LimitTrajectory::LimitTrajectory(double kappa) : kappa_(kappa) {
  check_kappa(kappa);
  cruises_ = kappa >= lemniscate_constant * lemniscate_constant;
  accel_end_ = cruises_ ? lemniscate_constant / (2 * std::sqrt(kappa)) : 0.5;
}

LimitState LimitTrajectory::at(double tau) const {
  const long double kappa = kappa_;
  if (tau > 0.5) {
    const LimitState mirror = at(1.0 - tau);
    return {mirror.w, -mirror.u};
  }
  if (tau > accel_end_) return {std::sqrt(kappa), 0.0L};
  return accelerating(kappa, tau);
}

LimitAccelMax limit_max_accel_ratio(const std::function<LimitState(double)>& trajectory,
                                    double kappa, double accel_end) {
  LimitAccelMax out;
  const long double k = kappa;
  auto consider = [&](double tau) {
    if (std::isnan(out.ratio)) return;  // a NaN anywhere is the answer
    const LimitState s = trajectory(tau);
    const double ratio = static_cast<double>(std::sqrt(s.u * s.u + s.w * s.w * s.w * s.w) / k);
    if (ratio > out.ratio || std::isnan(ratio)) {
      out.ratio = ratio;
      out.tau = tau;
    }
  };
  for (double tau : {0.0, accel_end, 0.5, 1.0 - accel_end, 1.0}) consider(tau);
  for (int i = 1; i < limits::limit_accel_samples; ++i) {
    consider(static_cast<double>(i) / limits::limit_accel_samples);
  }
  return out;
}

PhysicalLimit physical_limit(double kappa) {
  const LimitTrajectory trajectory(kappa);
  PhysicalLimit out;
  out.distance = physical_limit_normalized(kappa);
  out.cruises = trajectory.cruises();
  out.max_accel = limit_max_accel_ratio([&](double tau) { return trajectory.at(tau); }, kappa,
                                        trajectory.accel_end());
  return out;
}

}  // namespace arcverify

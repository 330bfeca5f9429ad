#include "arcverify/solver/physical_limit.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>

namespace arcverify {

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

}  // namespace arcverify

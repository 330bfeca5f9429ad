#pragma once
// The physical limit (docs/design.md §2.10): the largest distance of any trajectory at all, not
// only a polynomial, from rest to rest in t_f with |a| <= Phi on the arc. With w = theta' t_f and
// u = w': maximize the integral of w over [0, 1] subject to u^2 + w^4 <= kappa^2,
// w(0) = w(1) = 0. The optimum accelerates on the friction circle, cruises at w = sqrt(kappa)
// if it can, and brakes symmetrically.
#include <functional>

namespace arcverify {

// The lemniscate constant Gamma(1/4)^2 / (2 sqrt(2 pi)). On the friction circle (w' =
// sqrt(kappa^2 - w^4)) the normalized time from rest to the cruise speed sqrt(kappa) is
// varpi / (2 sqrt(kappa)) and the distance on the way pi/4; both ways fit in [0, 1], and the
// trajectory cruises, exactly when kappa >= varpi^2.
inline constexpr double lemniscate_constant = 2.62205755429211981046;

// s/c of the physical limit for kappa in [limits::kappa_min, limits::kappa_max]:
//   kappa >= varpi^2: sqrt(kappa) + pi/2 - varpi;
//   kappa <  varpi^2: asin(w_p^2 / kappa), w_p the peak speed, in the well-conditioned form
//                     atan2(sn(u)^2 / 2, cn(u)), u = sqrt(kappa / 2), Jacobi modulus 1/sqrt(2)
//                     (asin(x) loses half the digits as x -> 1 at the switch; cn does not).
double physical_limit_normalized(double kappa);

// A trajectory of the normalized problem at one tau, in long double: the physical limit's
// |a|/Phi is 1 identically, so its rounding must stay far below a double's ulp of 1.
struct LimitState {
  long double w = 0.0L;  // theta' t_f [rad]
  long double u = 0.0L;  // w' = theta'' t_f^2 [rad]
};

// The optimum's w(tau). Accelerating, tau in [0, accel_end]: w = sqrt(kappa) sl(sqrt(kappa) tau)
// with the lemniscate sine sl(y) = sd(sqrt(2) y) / sqrt(2) (Jacobi modulus 1/sqrt(2)), so
// u = kappa cn / dn^2 at v = sqrt(2 kappa) tau; cruising (kappa >= varpi^2), tau up to
// 1 - accel_end: w = sqrt(kappa), u = 0; braking: w(tau) = w(1 - tau), u(tau) = -u(1 - tau).
class LimitTrajectory {
 public:
  // InvalidInput for kappa outside [limits::kappa_min, limits::kappa_max].
  explicit LimitTrajectory(double kappa);

  double kappa() const { return kappa_; }
  bool cruises() const { return cruises_; }
  // Where the acceleration ends: varpi / (2 sqrt(kappa)) when it cruises, else 1/2 [-].
  double accel_end() const { return accel_end_; }
  LimitState at(double tau) const;

 private:
  double kappa_;
  bool cruises_;
  double accel_end_;
};

namespace limits {
// Equally spaced tau at which limit_max_accel_ratio evaluates a trajectory, besides its phase
// ends.
inline constexpr int limit_accel_samples = 64;
}  // namespace limits

struct LimitAccelMax {
  double ratio = 0.0;  // the largest sqrt(u^2 + w^4) / kappa at the samples, rounded once [-]
  double tau = 0.0;    // the first sample where it is reached [-]
};

// |a|/Phi of `trajectory` at tau = 0, accel_end, 1/2, 1 - accel_end, 1 and
// limits::limit_accel_samples equally spaced tau: a sampled maximum, no bound between samples.
// On the physical limit's trajectory it is 1 at every tau ((cn^2 + sn^4 / 4) / dn^4 = 1, since
// dn^2 = 1 - sn^2 / 2), so the samples test the trajectory's formulas: a wrong phase, speed or
// slope shows as a ratio above (or below) 1.
LimitAccelMax limit_max_accel_ratio(const std::function<LimitState(double)>& trajectory,
                                    double kappa, double accel_end);

// The physical limit at kappa: its distance and its own trajectory's |a|/Phi.
struct PhysicalLimit {
  double distance = 0.0;  // s/c = physical_limit_normalized(kappa) [rad]
  bool cruises = false;   // kappa >= varpi^2
  LimitAccelMax max_accel;
};
// InvalidInput for kappa outside [limits::kappa_min, limits::kappa_max].
PhysicalLimit physical_limit(double kappa);

}  // namespace arcverify

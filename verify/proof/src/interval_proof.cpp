#include "arcverify/proof/interval_proof.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>
#include <vector>

#include "ball.hpp"

namespace arcverify {
namespace {

using detail::Ball;
using detail::power;

// Bisection stops here: a piece this narrow that is not yet below kappa^2 is not provable in
// this precision (or not true), and so many pieces mean something is wrong.
constexpr double narrowest_piece = 1e-15;
constexpr long long box_budget = 200000;
// Ulps above the reported upper end tried for the upper proof (the reported end is rounded).
constexpr int upper_nudges = 64;

// Q = theta', P = theta'' and P' in normalized time, each a ball for a ball of tau.
struct Derivatives {
  Ball q, p, dp;
};

// The at-rest form theta1 = -(n-1)/n theta2 (exactly, in the reals) factored, with m = n-1:
// Q = m theta2 tau^(m-1) (1 - tau), P = m theta2 tau^(m-2) ((m-1) - m tau) and
// P' = m (m-1) theta2 tau^(m-3) ((m-2) - m tau); for n = 3, P' = -4 theta2. The same
// polynomials as theta1 tau^n + theta2 tau^(n-1) differentiated, without its cancelling terms
// (each factor is monotone on a piece, so the enclosures stay tight), and one power of tau.
Derivatives derivatives(int n, const Ball& theta2, const Ball& tau) {
  const long m = n - 1;
  const Ball one(1.0);
  const Ball low = n == 3 ? one : power(tau, static_cast<unsigned long>(n - 4));  // tau^(m-3)
  const Ball mid = n == 3 ? one : low * tau;                                      // tau^(m-2)
  const Ball scaled = theta2 * m;
  Derivatives d;
  d.q = scaled * mid * tau * (one - tau);
  d.p = scaled * mid * (Ball(static_cast<double>(m - 1)) - tau * m);
  d.dp =
      n == 3 ? theta2 * -4 : scaled * (m - 1) * low * (Ball(static_cast<double>(m - 2)) - tau * m);
  return d;
}

// h = P^2 + Q^4 and h' = 2 P P' + 4 Q^3 P.
Ball h_of(const Derivatives& d) {
  return d.p * d.p + power(d.q, 4);
}
Ball h_prime_of(const Derivatives& d) {
  return d.p * d.dp * 2 + power(d.q, 3) * d.p * 4;
}

struct Trajectory {
  int n;
  Ball theta2, kappa_squared;
  Ball h(const Ball& tau) const { return h_of(derivatives(n, theta2, tau)); }
  // Two enclosures of h over [a, b]; the piece is proved when either lies below kappa^2.
  bool below_on(double a, double b) const {
    const Ball piece = detail::interval(a, b);
    const Derivatives on_piece = derivatives(n, theta2, piece);
    if (certainly_le(h_of(on_piece), kappa_squared)) return true;
    const double m = a + (b - a) / 2;
    const Ball mean_value = h(Ball(m)) + h_prime_of(on_piece) * (piece - Ball(m));
    return certainly_le(mean_value, kappa_squared);
  }
};

// Bisects [0, 1] until every piece is below kappa^2; false with the reason otherwise.
bool prove_feasible(const Trajectory& t, long long& boxes, std::string& failure) {
  std::vector<std::pair<double, double>> pieces{{0.0, 1.0}};
  while (!pieces.empty()) {
    const auto [a, b] = pieces.back();
    pieces.pop_back();
    if (++boxes > box_budget) {
      failure = fmt::format("lower end: more than {} tau pieces", box_budget);
      return false;
    }
    if (t.below_on(a, b)) continue;
    const double m = a + (b - a) / 2;
    if (arb_gt(t.h(Ball(m)).get(), t.kappa_squared.get())) {
      failure = fmt::format("lower end: infeasible at tau = {:.17g}", m);
      return false;
    }
    if (b - a < narrowest_piece || m <= a || m >= b) {
      failure = fmt::format("lower end: not separated from the limit at tau = {:.17g}", m);
      return false;
    }
    pieces.emplace_back(a, m);
    pieces.emplace_back(m, b);
  }
  return true;
}

// The at-rest form for lambda2: theta2 = lambda2 t_f^(n-1), theta1 = -(n-1)/n theta2, exactly.
Trajectory at_rest(const Problem& p, double lambda2, const Ball& kappa2) {
  const Ball theta2 = Ball(lambda2) * power(Ball(p.tf), static_cast<unsigned long>(p.n - 1));
  return {p.n, theta2, kappa2};
}

}  // namespace

std::string arb_version_string() {
  return arb_version;
}

IntervalProof prove_interval(const Problem& p, double lower_lambda2, double upper_lambda2,
                             double upper_tau) {
  IntervalProof out;
  const Ball k2 = detail::kappa_squared(p, detail::ball_precision);
  const Trajectory lower = at_rest(p, lower_lambda2, k2);
  out.lower_feasible = prove_feasible(lower, out.boxes, out.failure);

  // Strictly above kappa^2 at one tau of [0, 1]: the upper end itself is infeasible.
  const bool tau_inside = upper_tau >= 0.0 && upper_tau <= 1.0;
  double candidate = upper_lambda2;
  for (int nudge = 0; tau_inside && nudge <= upper_nudges && !out.upper_infeasible; ++nudge) {
    if (certainly_gt(at_rest(p, candidate, k2).h(Ball(upper_tau)), k2)) {
      out.upper_infeasible = true;
      out.upper_lambda2 = candidate;
    }
    candidate = std::nextafter(candidate, INFINITY);
  }
  const char* separator = out.failure.empty() ? "" : "; ";
  if (!tau_inside) {
    out.failure +=
        fmt::format("{}upper end: tau = {:.17g} is outside [0, 1]", separator, upper_tau);
  } else if (!out.upper_infeasible) {
    out.failure += fmt::format("{}upper end: not infeasible at tau = {:.17g} within {} ulps",
                               separator, upper_tau, upper_nudges);
  }
  return out;
}

}  // namespace arcverify

#include "arcverify/solver/methods.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

MethodResult invalid_result(const std::string& method, const InvalidInput& error) {
  MethodResult r;
  r.method = method;
  r.status = Status::invalid;
  r.message = error.what();
  clear_numbers(r);
  return r;
}

void fill_derived_scaled(const Problem& problem, ScaledCoefficients k, MethodResult& r) {
  const double kap = kappa(problem);
  const auto max = certified_max_accel_ratio(problem.n, kap, k);
  r.max_accel_ratio = max.ratio;
  r.max_accel_at = max.tau * problem.tf;
  const auto end = normalized_derivatives(problem.n, k, 1.0);
  r.end_velocity = problem.c * end.q / problem.tf;
  r.s_max = problem.c * (k.theta1 + k.theta2);
}

}  // namespace

std::string_view to_string(Status status) {
  switch (status) {
    case Status::ok:
      return "ok";
    case Status::failed:
      return "failed";
    case Status::infeasible:
      return "infeasible";
    case Status::timeout:
      return "timeout";
    case Status::crashed:
      return "crashed";
    case Status::invalid:
      return "invalid";
  }
  return "failed";
}

std::optional<Status> status_from_string(std::string_view text) {
  for (Status s : {Status::ok, Status::failed, Status::infeasible, Status::timeout, Status::crashed,
                   Status::invalid}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

std::string_view to_string(ActiveBound bound) {
  switch (bound) {
    case ActiveBound::unknown:
      return "unknown";
    case ActiveBound::velocity_peak:
      return "velocity_peak";
    case ActiveBound::end_deceleration:
      return "end_deceleration";
    case ActiveBound::both:
      return "both";
    case ActiveBound::interior:
      return "interior";
  }
  return "unknown";
}

std::optional<ActiveBound> active_bound_from_string(std::string_view text) {
  for (ActiveBound b : {ActiveBound::unknown, ActiveBound::velocity_peak,
                        ActiveBound::end_deceleration, ActiveBound::both, ActiveBound::interior}) {
    if (to_string(b) == text) return b;
  }
  return std::nullopt;
}

void fill_derived(const Problem& problem, MethodResult& result) {
  fill_derived_scaled(problem, scale(problem, {result.lambda1, result.lambda2}), result);
}

ClosedFormBounds closed_form_bounds(int n, double kap) {
  return {std::sqrt(kap) * std::pow((n - 1.0) / (n - 2.0), n - 2), kap / (n - 1.0)};
}

MethodResult closed_form(const Problem& problem, double constant_perturbation) {
  const auto start = Clock::now();
  try {
    validate(problem);
  } catch (const InvalidInput& e) {
    return invalid_result("closed_form", e);
  }
  const int n = problem.n;
  auto bounds = closed_form_bounds(n, kappa(problem));
  bounds.velocity_peak *= 1.0 + constant_perturbation;
  bounds.end_deceleration *= 1.0 + constant_perturbation;
  MethodResult r;
  r.method = "closed_form";
  r.status = Status::ok;
  const double theta2 = std::min(bounds.velocity_peak, bounds.end_deceleration);  // eq. (8a)
  const double gap = std::abs(bounds.velocity_peak - bounds.end_deceleration) / theta2;
  r.active_bound = gap <= tol::active_bound_tie                     ? ActiveBound::both
                   : bounds.velocity_peak < bounds.end_deceleration ? ActiveBound::velocity_peak
                                                                    : ActiveBound::end_deceleration;
  r.message = "corrected eqs. (8a), (8b), (10); active: " + std::string(to_string(r.active_bound));
  r.lambda2 = theta2 / std::pow(problem.tf, n - 1);
  r.lambda1 = -(n - 1.0) / (n * problem.tf) * r.lambda2;  // eq. (8b)
  fill_derived_scaled(problem, at_rest_at_end(n, theta2), r);
  r.s_max = problem.c * theta2 / n;  // eq. (10): c lambda2 t_f^(n-1) / n
  r.wall_time_s = seconds_since(start);
  return r;
}

MethodResult paper_printed(const Problem& problem) {
  const auto start = Clock::now();
  try {
    validate(problem);
  } catch (const InvalidInput& e) {
    return invalid_result("paper_printed", e);
  }
  const int n = problem.n;
  const double tf = problem.tf;
  const double root = std::sqrt(problem.phi / problem.c);  // Phi^(1/2) c^(-1/2)
  // Eq. (8a) as printed.
  const double first = root / std::pow(tf, n - 2) * std::pow((n - 1.0) / (n - 2.0), n - 2);
  const double second = root * (-1.0 / (n - 1.0)) / std::pow(tf, n - 3);
  MethodResult r;
  r.method = "paper_printed";
  r.status = Status::ok;
  r.lambda2 = std::min(first, second);
  r.lambda1 = -(n - 1.0) / (n * tf) * r.lambda2;  // eq. (8b) as printed
  r.active_bound = second < first ? ActiveBound::end_deceleration : ActiveBound::velocity_peak;
  fill_derived(problem, r);
  r.s_max = problem.c * std::pow(tf, n - 1) * r.lambda2 / n;  // eq. (10) as printed
  r.message =
      "eqs. (8a)-(10) as printed: second bound sqrt(phi/c)(-1/(n-1))/tf^(n-3) is negative, so "
      "min() picks it";
  // The printed examples (eqs. 12, 16, 19) use |phi c^-1 / (-(n-1) tf^(n-3))| and print
  // s(t) = theta(t), without the factor c.
  if (n == 3) {
    const double l2 = std::min(std::abs(2.0 * root / tf), std::abs(problem.phi / problem.c / -2.0));
    r.example_s_max = (-(2.0 / (3.0 * tf)) * std::pow(tf, 3) + tf * tf) * l2;  // eq. (12)
  } else if (n == 4) {
    const double l2 = std::min(std::abs(9.0 / 4.0 * root / (tf * tf)),
                               std::abs(problem.phi / problem.c / (-3.0 * tf)));
    r.example_s_max = (-(3.0 / (4.0 * tf)) * std::pow(tf, 4) + std::pow(tf, 3)) * l2;  // (16)
  } else if (n == 5) {
    const double l2 = std::min(std::pow(4.0 / 3.0, 3) * root / std::pow(tf, 3),
                               std::abs(problem.phi / problem.c / (-4.0 * tf * tf)));
    r.example_s_max = (-(4.0 / (5.0 * tf)) * std::pow(tf, 5) + std::pow(tf, 4)) * l2;  // (19)
  }
  r.wall_time_s = seconds_since(start);
  return r;
}

double largest_feasible_theta2_at(int n, double kap, double tau) {
  // At rest at the end: Q = theta2 q, P = theta2 p with q, p of DESIGN §1. The largest theta2
  // with theta2^2 p^2 + theta2^4 q^4 <= kappa^2 is sqrt(2 kappa^2 / (p^2 + sqrt(p^4 + 4 q^4
  // kappa^2))): the stable root of the quadratic in theta2^2.
  const auto d = normalized_derivatives(n, at_rest_at_end(n, 1.0), tau);
  const double p2 = d.p * d.p;
  const double denominator = p2 + std::hypot(p2, 2.0 * d.q * d.q * kap);
  if (denominator == 0.0) return std::numeric_limits<double>::infinity();
  return kap * std::sqrt(2.0 / denominator);
}

CertifiedOptions default_certified_options() {
  return {tol::certified_lower_step, 100, 32};
}

MethodResult certified(const Problem& problem, const CertifiedOptions& options) {
  const auto start = Clock::now();
  try {
    validate(problem);
    if (!(options.lower_step > 0.0) || options.lower_step * 4 > tol::certified_interval_width) {
      throw InvalidInput("certified.lower_step must be in (0, " +
                         std::to_string(tol::certified_interval_width / 4) + "]");
    }
    if (options.max_rounds < 1) throw InvalidInput("certified.max_rounds must be >= 1");
    if (options.samples < 1) throw InvalidInput("certified.samples must be >= 1");
  } catch (const InvalidInput& e) {
    return invalid_result("certified", e);
  }
  const int n = problem.n;
  const double kap = kappa(problem);
  MethodResult r;
  r.method = "certified";
  r.options = {{"lower_step", options.lower_step},
               {"max_rounds", static_cast<long long>(options.max_rounds)},
               {"samples", static_cast<long long>(options.samples)}};

  // Upper bound: the largest feasible theta2 at any single tau bounds the optimum; seed it from
  // a uniform sample (no assumption about which points bind).
  double upper = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= options.samples; ++i) {
    upper = std::min(upper,
                     largest_feasible_theta2_at(n, kap, static_cast<double>(i) / options.samples));
  }
  r.evaluations = options.samples;

  // Cutting rounds: try a lower end just below the upper bound; if its certified maximum
  // exceeds 1, the point where it does gives a smaller upper bound.
  // The lower end is certified as it is reported: in lambda2, converted back to theta2.
  const double tf_power = std::pow(problem.tf, n - 1);
  int widen = 1;
  bool certified_lower = false;
  double lower_lambda2 = 0.0;
  AccelMax at_lower;
  while (r.iterations < options.max_rounds) {
    ++r.iterations;
    const double trial_lambda2 = upper * (1.0 - widen * options.lower_step) / tf_power;
    const double trial = trial_lambda2 * tf_power;
    at_lower = certified_max_accel_ratio(n, kap, at_rest_at_end(n, trial));
    r.evaluations += at_lower.candidates;
    const double cut = largest_feasible_theta2_at(n, kap, at_lower.tau);
    ++r.evaluations;
    if (at_lower.ratio + at_lower.error_bound <= 1.0) {
      // The argmax at a point this close to the optimum is the binding point: its bound is
      // the sharpest upper end.
      lower_lambda2 = trial_lambda2;
      upper = std::min(upper, cut);
      certified_lower = true;
      break;
    }
    if (cut < trial) {
      upper = cut;
    } else if (++widen * options.lower_step > tol::certified_interval_width) {
      break;  // only rounding separates trial from the bound, and the interval may not widen
    }
  }
  if (!certified_lower) {
    r.status = Status::failed;
    r.message =
        "no certified-feasible lower end within " + std::to_string(r.iterations) + " rounds";
    const double lower = upper * (1.0 - widen * options.lower_step);
    lower_lambda2 = lower / tf_power;
  } else {
    r.status = Status::ok;
    r.message = "theta2* in [lo, hi] after " + std::to_string(r.iterations) +
                " rounds; lo certified feasible, lambda2 = hi (the binding point's bound)";
  }
  // The point estimate is the upper end: it is the largest feasible theta2 at the binding
  // point, accurate to a few ulps, while the lower end sits a deliberate step below.
  r.lambda2 = upper / tf_power;
  r.lambda1 = -(n - 1.0) / (n * problem.tf) * r.lambda2;
  r.lambda2_interval = std::make_pair(lower_lambda2, upper / tf_power);
  fill_derived_scaled(problem, at_rest_at_end(n, upper), r);
  r.s_max = problem.c * upper / n;

  // Which points bind at the optimum, found from the candidates, not assumed. Near a flat
  // maximum several candidates bind; points closer than tol::binding_cluster form one cluster,
  // named by the special point it contains.
  const double tau_peak = (n - 2.0) / (n - 1.0);
  const auto optimum = at_rest_at_end(n, upper);
  std::vector<double> binding_points;
  for (double tau : accel_candidates(n, optimum)) {
    if (accel_ratio(n, kap, optimum, tau) >= 1.0 - tol::binding_point) {
      binding_points.push_back(tau);
    }
  }
  bool at_peak = false, at_end = false, elsewhere = false;
  std::string binding;
  for (std::size_t i = 0; i < binding_points.size();) {
    std::size_t j = i;
    bool peak = false, end = false;
    for (; j < binding_points.size() &&
           binding_points[j] - binding_points[i] <= tol::binding_cluster * (j - i + 1);
         ++j) {
      const double tau = binding_points[j];
      peak = peak || std::abs(tau - tau_peak) <= tol::binding_tau;
      // For n = 3 the start acceleration |theta''(0)| = 2 lambda2 equals the end deceleration
      // exactly, so t = 0 binds with t = t_f: the same bound, not a new one.
      end = end || tau >= 1.0 - tol::binding_tau || (n == 3 && tau <= tol::binding_tau);
    }
    binding += (binding.empty() ? "" : ", ") + std::to_string(binding_points[i]);
    at_peak = at_peak || peak;
    at_end = at_end || end;
    elsewhere = elsewhere || (!peak && !end);
    i = j;
  }
  r.active_bound = elsewhere           ? ActiveBound::interior
                   : at_peak && at_end ? ActiveBound::both
                   : at_peak           ? ActiveBound::velocity_peak
                   : at_end            ? ActiveBound::end_deceleration
                                       : ActiveBound::unknown;
  r.message += "; binding at tau = " + binding;
  r.wall_time_s = seconds_since(start);
  return r;
}

}  // namespace arcverify

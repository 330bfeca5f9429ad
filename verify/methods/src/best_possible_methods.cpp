// The methods that answer the reader's next question (docs/design.md §2.9, §2.10): how far the
// two-term family is from the best polynomial of its degree and from the physical limit of any
// trajectory.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <variant>

#include "adapters.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/physical_limit.hpp"

namespace arcverify::detail {
namespace {

// The limit's run record: its distance as s_max and as a one-point bracket, and its own
// trajectory's |a|/Phi (limit_max_accel_ratio), which the feasibility check judges.
MethodResult run_physical_limit(const Problem& p) {
  PhysicalLimit limit;
  try {
    validate(p);
    limit = physical_limit(kappa(p));
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  MethodResult r;
  const double s = limit.distance;
  r.status = Status::ok;
  r.lambda1 = r.lambda2 = std::numeric_limits<double>::quiet_NaN();
  r.s_max = s * p.c;
  r.s_bracket = std::make_pair(r.s_max, r.s_max);
  r.max_accel_ratio = limit.max_accel.ratio;
  r.max_accel_at = limit.max_accel.tau * p.tf;
  r.end_velocity = 0.0;
  r.message = limit.cruises ? fmt::format("cruises: sqrt(kappa) + pi/2 - varpi = {:.15g}", s)
                            : fmt::format(
                                  "no cruise (kappa < varpi^2): asin(sd(sqrt(kappa/2))^2 / 2) "
                                  "= {:.15g}",
                                  s);
  return r;
}

}  // namespace

std::vector<MethodSpec> best_possible_methods() {
  std::vector<MethodSpec> methods;
  methods.push_back({"physical_limit",
                     "the physical limit of any trajectory, in closed form (docs/design.md §2.10)",
                     MethodRole::bound,
                     tol::method::physical_limit,
                     {},
                     [](const Problem& p, const Options&) { return run_physical_limit(p); },
                     BoundKind::limit});
  methods.push_back(general_poly_method());
  methods.push_back(general_poly_slsqp_method());
  methods.push_back(limit_transcription_method());
  return methods;
}

}  // namespace arcverify::detail

namespace arcverify {

std::optional<BoundKind> bound_kind_of(std::string_view method) {
  const MethodSpec* spec = find_method(method);
  return spec ? spec->bound : std::nullopt;
}

long long polynomial_degree(const MethodResult& r, const Problem& p) {
  for (const auto& [key, value] : r.options) {
    if (key == "degree" && std::holds_alternative<long long>(value) &&
        std::get<long long>(value) != 0) {
      return std::get<long long>(value);
    }
  }
  return p.n;
}

}  // namespace arcverify

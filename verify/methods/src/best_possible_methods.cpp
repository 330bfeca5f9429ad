// The methods that answer the reader's next question (DESIGN §7): how far the two-term family
// is from the best polynomial of its degree and from the physical limit of any trajectory.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <variant>

#include "adapters.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/physical_limit.hpp"

namespace arcverify::detail {
namespace {

MethodResult physical_limit(const Problem& p) {
  try {
    validate(p);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  MethodResult r;
  const double k = kappa(p);
  const double s = physical_limit_normalized(k);
  r.status = Status::ok;
  r.lambda1 = r.lambda2 = std::numeric_limits<double>::quiet_NaN();
  r.s_max = s * p.c;
  r.s_bracket = std::make_pair(r.s_max, r.s_max);
  r.max_accel_ratio = 1.0;  // on the friction circle while accelerating and braking
  r.max_accel_at = 0.0;
  r.end_velocity = 0.0;
  r.message = k >= lemniscate_constant * lemniscate_constant
                  ? fmt::format("cruises: sqrt(kappa) + pi/2 - varpi = {:.15g}", s)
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
                     "the physical limit of any trajectory, in closed form (DESIGN §7)",
                     MethodRole::bound,
                     tol::method::physical_limit,
                     {},
                     [](const Problem& p, const Options&) { return physical_limit(p); },
                     {},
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

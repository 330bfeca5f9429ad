#include "arcverify/results/method_result.hpp"

namespace arcverify {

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
    case Status::missing:
      return "missing";
  }
  return "failed";
}

std::optional<Status> status_from_string(std::string_view text) {
  for (Status s : {Status::ok, Status::failed, Status::infeasible, Status::timeout, Status::crashed,
                   Status::invalid, Status::missing}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

void set_derived(MethodResult& r, const Derived& d) {
  r.max_accel_ratio = d.max_accel.ratio;
  r.max_accel_at = d.max_accel_at;
  r.end_velocity = d.end_velocity;
  r.s_max = d.distance;
}

void fill_derived(const Problem& problem, MethodResult& result) {
  set_derived(result, derive(problem, Coefficients{result.lambda1, result.lambda2}));
}

MethodResult invalid_result(const std::string& method, const InvalidInput& error) {
  MethodResult r;
  r.method = method;
  r.status = Status::invalid;
  r.message = error.what();
  clear_numbers(r);
  return r;
}

}  // namespace arcverify

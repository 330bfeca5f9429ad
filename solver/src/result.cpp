#include "arcverify/solver/result.hpp"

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

}  // namespace arcverify

#include "arcverify/solver/active_bound.hpp"

namespace arcverify {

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

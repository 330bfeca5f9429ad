#pragma once
// Which constraint of the closed form binds at an optimum (docs/design.md §2.1).
#include <optional>
#include <ostream>
#include <string_view>

namespace arcverify {

enum class ActiveBound {
  unknown,           // the method does not know (JSON null)
  velocity_peak,     // |a| = Phi at the velocity peak t* = (n-2)/(n-1) t_f
  end_deceleration,  // |a| = Phi at t = t_f
  both,              // both, at an exact tie
  interior,          // |a| = Phi somewhere else: a finding about the paper's reasoning
};
std::string_view to_string(ActiveBound bound);
std::optional<ActiveBound> active_bound_from_string(std::string_view text);

inline std::ostream& operator<<(std::ostream& out, ActiveBound b) {
  return out << to_string(b);
}

}  // namespace arcverify

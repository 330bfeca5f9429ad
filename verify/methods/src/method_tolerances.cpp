#include "arcverify/methods/method_tolerances.hpp"

#include "arcverify/methods/catalogue.hpp"

namespace arcverify {

MethodTolerance effective_tolerance(const std::string& method,
                                    const ToleranceOverrides& overrides) {
  MethodTolerance t;
  if (const MethodSpec* spec = find_method(method); spec && spec->tolerance) t = *spec->tolerance;
  if (const auto it = overrides.find(method); it != overrides.end()) {
    if (it->second.s_max_rel > 0) t.s_max_rel = it->second.s_max_rel;
    if (it->second.feasibility > 0) t.feasibility = it->second.feasibility;
  }
  return t;
}

}  // namespace arcverify

#include "arcverify/methods/method_takes.hpp"

#include "general_exchange.hpp"

namespace arcverify {

void check_method_takes(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides) {
  if (spec.bound != BoundKind::polynomial) return;
  try {
    detail::check_general_case(
        problem, detail::general_options_from(merged_options(spec, overrides)).degree);
  } catch (const InvalidInput& e) {
    throw InvalidInput(spec.name + ": " + e.what());
  }
}

}  // namespace arcverify

// Test-only methods that crash or hang on chosen cases, to prove that a sweep records them and
// loses nothing else. Registered only when ARCVERIFY_FAULT_METHODS=1 is in the environment.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "adapters.hpp"
#include "arcverify/solver/methods.hpp"

namespace arcverify::detail {

std::vector<MethodSpec> fault_methods() {
  const char* enabled = std::getenv("ARCVERIFY_FAULT_METHODS");
  if (!enabled || std::string(enabled) != "1") return {};
  return {
      {"fault_crash",
       "test only: aborts on cases with n = crash_n, else closed_form",
       {{"crash_n", 4LL}},
       [](const Problem& p, const Options& o) {
         if (p.n == option_int(o, "crash_n")) std::abort();
         return closed_form(p);
       }},
      {"fault_hang",
       "test only: never returns on cases with n = hang_n, else closed_form",
       {{"hang_n", 5LL}},
       [](const Problem& p, const Options& o) {
         while (p.n == option_int(o, "hang_n")) std::this_thread::sleep_for(std::chrono::hours(1));
         return closed_form(p);
       }},
  };
}

}  // namespace arcverify::detail

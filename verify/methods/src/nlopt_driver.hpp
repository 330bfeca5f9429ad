#pragma once
// Internal: one NLopt solve on the node set of the exchange (exchange.hpp): the problem and its
// stopping rules set from a method's options, NLopt's own exceptions and stops turned into
// statuses, restarts from a stalled point, and the solve with the nodes apart after one as
// their maximum ran out of evaluations.
#include <array>
#include <string>
#include <string_view>

#include "arcverify/methods/exchange.hpp"
#include "arcverify/methods/method_options.hpp"

namespace arcverify::detail {

enum class NloptForm {
  two_variables,  // lambda1 and lambda2 with the equality v(t_f) = 0
  one_variable    // lambda2 alone, the equality eliminated
};

// What a method is to the driver.
struct NloptShape {
  const char* method;
  const char* description;
  NloptForm form;
  bool maxeval_is_normal_stop;  // a global stochastic method stops by its evaluation budget
};

bool has_option(const Options& o, std::string_view key);

// One inner solve of the exchange from `start`. Throws InvalidInput for an option value NLopt
// refuses (bad input, not a solver failure); every other failure is a status with its message.
InnerOutcome nlopt_inner_solve(const NloptShape& shape, const Options& o, const Formulation& f,
                               const std::array<double, 2>& start);

}  // namespace arcverify::detail

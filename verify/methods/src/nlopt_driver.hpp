#pragma once
// Internal: one NLopt solve on the node set of the exchange (exchange.hpp): the problem and its
// stopping rules set from a method's options, NLopt's own exceptions and stops turned into
// statuses, restarts from a stalled point, and the solve with the nodes apart after one as
// their maximum ran out of evaluations.
#include <array>
#include <optional>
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

// A method's NLopt options, read once from its complete option set (nlopt_options_from); the
// defaults are each method's (nlopt_methods.cpp). An optional is absent where the method does not
// carry that option: its algorithm takes none.
struct NloptOptions {
  int restarts = 0;                    // fresh starts from a stalled point at most
  double restart_inactive = 0.0;       // a stop with every node below -restart_inactive stalled [-]
  std::string algorithm;               // NLopt's name of it
  double constraint_tol = 0.0;         // of each constraint [-]
  double ftol_rel = 0.0;               // [-]
  double xtol_rel = 0.0;               // [-]
  int maxeval = 0;                     // per solve, and the local optimizer's
  double max_time_s = 0.0;             // per solve [s]
  double box = 0.0;                    // bounds of the scaled variables [-]
  std::optional<double> initial_step;  // derivative-free local algorithms [-]
  std::optional<int> inner_maxeval;    // MMA and CCSA (with dual_maxeval)
  int dual_maxeval = 0;                // MMA and CCSA
  std::optional<std::string> node_constraints;  // MMA and CCSA: "max" or "each"
  std::string local_algorithm;                  // the AUGLAG family's local optimizer
  double local_ftol_rel = 0.0;                  // [-]
  double local_xtol_rel = 0.0;                  // [-]
  std::optional<long long> seed;                // global algorithms
  std::optional<int> population;                // ISRES; 0: NLopt's
  std::optional<int> population_up_to_degree;   // ISRES: above it, population 0
};
NloptOptions nlopt_options_from(const Options& o);

// One inner solve of the exchange from `start`. Throws InvalidInput for an option value NLopt
// refuses (bad input, not a solver failure); every other failure is a status with its message.
InnerOutcome nlopt_inner_solve(const NloptShape& shape, const NloptOptions& o, const Formulation& f,
                               const std::array<double, 2>& start);

}  // namespace arcverify::detail

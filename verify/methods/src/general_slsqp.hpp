#pragma once
// Internal: NLopt SLSQP's solve of the general polynomial problem on one node set. It is
// general_poly_slsqp's inner solver, and the seed of general_poly's exchange (general_ipopt).
#include <Eigen/Dense>

#include "arcverify/methods/method_options.hpp"
#include "general_exchange.hpp"

namespace arcverify::detail {

// The solver's own options (general_poly_slsqp's; general_poly's seed takes the defaults).
struct GeneralSlsqpOptions {
  double ftol_rel = 1e-14;        // NLopt's ftol_rel, and its xtol_rel [-]
  double constraint_tol = 1e-12;  // NLopt's tolerance of each node constraint [-]
  int maxeval = 2000;             // evaluations per solve
  double max_time_s = 10.0;       // NLopt's maxtime per solve [s]
};
// SLSQP on f's nodes from start. SLSQP has no multipliers: the result's mu is empty.
GeneralInnerOutcome general_slsqp_solve(const GeneralSlsqpOptions& o, const GeneralFormulation& f,
                                        const Eigen::VectorXd& start);

}  // namespace arcverify::detail

#pragma once
// Internal: NLopt SLSQP's solve of the general polynomial problem on one node set. It is
// general_poly_slsqp's inner solver, and the seed of general_poly's exchange (general_ipopt).
#include <Eigen/Dense>

#include "arcverify/methods/method_options.hpp"
#include "general_exchange.hpp"

namespace arcverify::detail {

// The solver's own options and their defaults: ftol_rel (also xtol_rel), constraint_tol,
// maxeval, max_time_s.
Options general_slsqp_solver_defaults();
// SLSQP on f's nodes from start, with o's values of those options. SLSQP has no multipliers:
// the result's mu is empty.
GeneralInnerOutcome general_slsqp_solve(const Options& o, const GeneralFormulation& f,
                                        const Eigen::VectorXd& start);

}  // namespace arcverify::detail

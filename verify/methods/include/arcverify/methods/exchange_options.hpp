#pragma once
// The options of the exchange method (docs/design.md §2.6), defined once: every optimizer starts
// from these defaults, states its own departures from them by name, and echoes all of them.
#include "arcverify/methods/option_table.hpp"

namespace arcverify {

struct ExchangeOptions {
  int nodes = 16;                  // initial uniform nodes, both ends included
  int max_rounds = 20;             // solves at most
  double feasibility_tol = 1e-10;  // certified max |a|/Phi may exceed 1 by this [-]
  double start = 0.5;              // first point: theta2 = start * U, at rest at the end [-]
  // At the optimum of this problem the constraint is active (the objective grows with theta2
  // along v(t_f) = 0, and |a| with |theta2|): a point whose certified max |a|/Phi is below
  // 1 - active_tol is not optimal, whatever the solver said [-].
  double active_tol = 1e-8;
  // Add the start point's worst tau as a node before the first solve (it saves Ipopt a re-solve,
  // docs/performance.md; SLSQP then stops on roundoff on a few velocity-peak cases).
  bool start_exchange = false;
  // Samples for the a-priori scale U of the variables, uniform in tau^(n-1) (tau = 1 among them).
  int scale_samples = 8;
};

// The exchange's rows of an optimizer's option table, with `defaults` (the method's own), in the
// order echoed: nodes, max_rounds, start, start_exchange, feasibility_tol, active_tol,
// scale_samples.
OptionTable exchange_option_table(const ExchangeOptions& defaults);
// Reads them back from a complete option set.
ExchangeOptions exchange_options_from(const Options& options);

}  // namespace arcverify

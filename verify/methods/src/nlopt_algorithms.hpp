#pragma once
// Internal: NLopt's algorithms by name, with what each can take (NLopt's algorithm list:
// derivatives, nonlinear inequality and equality constraints, a subsidiary local optimizer,
// global). It decides which formulation a `nlopt:NAME` method uses, and refuses the ones that
// cannot take this problem's constraint.
#include <nlopt.hpp>

#include <optional>
#include <string>
#include <vector>

namespace arcverify::detail {

struct NloptAlgorithm {
  const char* name;  // NLopt's, without the NLOPT_ prefix
  nlopt::algorithm id;
  bool gradient;                // LD_ / GD_: uses derivatives
  bool inequality;              // takes nonlinear inequality constraints itself
  bool equality;                // takes nonlinear equality constraints itself
  bool global;                  // a global search: its evaluation budget is its normal stop
  bool needs_local;             // AUGLAG family: runs a subsidiary local optimizer
  bool local_needs_inequality;  // AUGLAG_EQ: the local optimizer gets the inequalities
};

const std::vector<NloptAlgorithm>& nlopt_algorithms();
const NloptAlgorithm* find_nlopt_algorithm(const std::string& name);
// False for an algorithm this NLopt build left out.
bool compiled_in(const NloptAlgorithm& a);
// This problem has a semi-infinite inequality: an algorithm takes it if it takes inequalities
// itself (the AUGLAG family does, through its subsidiary optimizer) and is compiled in.
bool takes_this_problem(const NloptAlgorithm& a);
// GN_AGS takes its constraints one at a time (no add_inequality_mconstraint).
bool takes_vector_constraints(const NloptAlgorithm& a);
// "LD_CCSAQ, LD_MMA, ..." of those that do, for messages.
std::string algorithms_that_fit();
// The local optimizers AUGLAG may run (every local algorithm; AUGLAG_EQ: those that take
// inequalities).
std::vector<std::string> local_algorithms(bool need_inequality);

}  // namespace arcverify::detail

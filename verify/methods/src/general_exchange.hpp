#pragma once
// Internal: the exchange method on the general polynomial problem (docs/design.md §2.9), and its
// two-sided certificate. Solve on the node set; find the worst point of [0, 1] by the certified
// maximum; add it and re-solve from the last point. At the end the point scaled into certified
// feasibility is the lower end of the bracket, the Lagrangian dual with the solver's (or
// estimated) multipliers the upper end.
#include <Eigen/Dense>
#include <functional>
#include <string>

#include "arcverify/methods/method_options.hpp"
#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"
#include "general_formulation.hpp"

namespace arcverify::detail {

// What one solve on a fixed node set reports (the general problem's InnerOutcome).
struct GeneralInnerOutcome {
  Status status = Status::failed;
  std::string message;
  Eigen::VectorXd y;
  Eigen::VectorXd mu;  // multipliers of the node constraints; empty if the solver has none
  bool point_usable = false;
  long long iterations = 0;
  long long evaluations = 0;
};

// start_mu: the last round's node multipliers, zeros for the nodes added since; empty on the
// first round. A solver that can warm-start its duals uses it.
using GeneralInnerSolve = std::function<GeneralInnerOutcome(
    const GeneralFormulation&, const Eigen::VectorXd& start, const Eigen::VectorXd& start_mu)>;

struct GeneralOptions {
  int degree = 0;  // 0: the case's n
  int nodes = 0;   // initial uniform nodes; 0: 4 (m - 2) + 9
  int max_rounds = 60;
  // Certified max |a| / Phi - 1 that ends the exchange; the scaling into feasibility then costs
  // the lower end at most this (relative).
  double feasibility_tol = 1e-8;
  // (upper - lower) / lower of an ok result. The dual end loosens at large kappa (how much, on
  // grids/best_possible.toml: docs/science.md); the default leaves room for it.
  double bracket_tol = 1e-3;
};

// The options every general-polynomial method takes, with defaults, and reading them back.
Options general_option_list(const GeneralOptions& defaults);
GeneralOptions general_options_from(const Options& o);
void check_general_options(const Options& o);
// Refuses a case whose degree (the option, or the case's n) the general family cannot take:
// InvalidInput naming the degree and the family's range (MethodSpec::takes).
void check_general_case(const Problem& problem, int degree_option);

// Fills everything but method, options and wall time. s_max is the bracket's lower end.
// With a seed, the seed's exchange runs first and solve's continues from its last point, nodes
// and estimated multipliers (or from the uniform nodes, where the seed gives no point); the
// bracket is solve's.
MethodResult solve_general(const Problem& problem, const GeneralOptions& options,
                           const GeneralInnerSolve& solve, const GeneralInnerSolve* seed = nullptr);

}  // namespace arcverify::detail

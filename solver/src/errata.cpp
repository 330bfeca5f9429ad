#include "arcverify/solver/errata.hpp"

#include <cmath>
#include <limits>

#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/paper_printed.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {
namespace {

bool differs(double printed, double corrected) {
  return !(std::abs(printed - corrected) <= tol::closed_form_vs_certified * std::abs(corrected));
}

}  // namespace

std::vector<ErratumCheck> check_errata(const Problem& problem) {
  validate(problem);
  const int n = problem.n;
  const double tf = problem.tf;
  const auto corrected = closed_form(problem);
  const auto printed = paper_printed(problem);
  std::vector<ErratumCheck> out;

  {
    ErratumCheck e;
    e.id = "end-condition-power";
    e.equations = "(7c), (7e)";
    e.description =
        "the end condition is raised to the 4th power; it is a square, so the end-deceleration "
        "bound on lambda2 is (phi/c)/((n-1) tf^(n-3)), not sqrt(phi/c)/((n-1) tf^(n-3))";
    e.quantity = "end-deceleration bound on |lambda2| [rad/s^(n-1)]";
    e.printed = std::sqrt(problem.phi / problem.c) / ((n - 1.0) * std::pow(tf, n - 3));
    e.corrected = problem.phi / problem.c / ((n - 1.0) * std::pow(tf, n - 3));
    e.bites = differs(e.printed, e.corrected);
    out.push_back(e);
  }
  {
    ErratumCheck e;
    e.id = "second-term-sign";
    e.equations = "(7e), (8a), (8b), (9), (10)";
    e.description =
        "the second term of the min carries a factor -1/(n-1): it is negative, so min() picks "
        "it and the printed s_max is negative";
    e.quantity = "s_max [m]";
    e.printed = printed.s_max;
    e.corrected = corrected.s_max;
    e.bites = differs(e.printed, e.corrected);
    out.push_back(e);
  }
  {
    ErratumCheck e;
    e.id = "examples-missing-c";
    e.equations = "(12), (16), (19) and the n = 3 maximum distance";
    e.description =
        "the example trajectories give theta, not s = c theta: they agree only at c = 1 "
        "(printed examples exist for n = 3, 4, 5)";
    e.quantity = "example s_max [m]";
    e.printed = printed.example_s_max.value_or(std::numeric_limits<double>::quiet_NaN());
    e.corrected = corrected.s_max;
    e.bites = printed.example_s_max.has_value() && differs(e.printed, e.corrected);
    out.push_back(e);
  }
  {
    ErratumCheck e;
    e.id = "strict-inequality";
    e.equations = "(4), (5), (6b)";
    e.description =
        "the constraint is written |a| < phi; the optimum reaches |a| = phi, so with '<' the "
        "supremum is not attained and the problem has no maximum";
    e.quantity = "certified max |a|/phi of the optimum [-]";
    e.printed = corrected.derived.max_accel.ratio;
    e.corrected = 1.0;
    e.bites = corrected.derived.max_accel.ratio >= 1.0 - tol::closed_form_feasibility;
    out.push_back(e);
  }
  return out;
}

}  // namespace arcverify

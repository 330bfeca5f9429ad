#include "general_exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/general_max.hpp"

namespace arcverify::detail {

Options general_option_list(const GeneralOptions& d) {
  return {{"degree", static_cast<long long>(d.degree)},
          {"nodes", static_cast<long long>(d.nodes)},
          {"max_rounds", static_cast<long long>(d.max_rounds)},
          {"feasibility_tol", d.feasibility_tol},
          {"bracket_tol", d.bracket_tol}};
}

GeneralOptions general_options_from(const Options& o) {
  auto as_int = [&](const char* key) {
    return static_cast<int>(std::clamp<long long>(option_int(o, key), INT_MIN, INT_MAX));
  };
  return {as_int("degree"), as_int("nodes"), as_int("max_rounds"),
          option_double(o, "feasibility_tol"), option_double(o, "bracket_tol")};
}

void check_general_options(const Options& o) {
  if (option_int(o, "degree") != 0) {
    require_between(o, "degree", limits::general_degree_min, limits::general_degree_max);
  }
  require_between(o, "nodes", 0, 100000);
  require_between(o, "max_rounds", 1, 100000);
  require_between(o, "feasibility_tol", 0.0, 1e-2);
  require_between(o, "bracket_tol", 0.0, 1.0);
}

namespace {

// The problem is symmetric under time reversal (theta(1) - theta(1 - tau) has the same |a| at
// tau as theta at 1 - tau, and the same distance), and convex, so its optimum can be taken
// symmetric: every node comes with its mirror. The worst points come in mirrored pairs, and
// adding both at once saves the exchange a round for each mirror it would find later.
void add_node_and_mirror(GeneralFormulation& f, double tau) {
  if (!f.has_node(tau)) f.add_node(tau);
  if (!f.has_node(1.0 - tau)) f.add_node(1.0 - tau);
}

// Besides the certified worst point, every local maximum of h above the limit on a uniform
// sample becomes a node: one re-solve then fixes several violations, not one. The basis rows
// at the samples are computed once a case (on the first round that needs them), so that each
// round's scan is two matrix-vector products.
class SampledViolations {
 public:
  void add_to(GeneralFormulation& f, const Eigen::VectorXd& y, double limit) {
    if (q_.rows() == 0) tabulate(f.basis());
    const Eigen::VectorXd c = f.coefficients(y);
    const Eigen::ArrayXd q = (q_ * c).array(), p = (p_ * c).array();
    const Eigen::ArrayXd ratio = (p.square() + q.square().square()).sqrt() / f.kappa();
    for (int i = 1; i < samples; ++i) {
      if (ratio[i] > limit && ratio[i] >= ratio[i - 1] && ratio[i] >= ratio[i + 1]) {
        add_node_and_mirror(f, static_cast<double>(i) / samples);
      }
    }
  }

 private:
  static constexpr int samples = 2048;

  void tabulate(const GeneralBasis& basis) {
    q_.resize(samples + 1, basis.size());
    p_.resize(samples + 1, basis.size());
    Eigen::VectorXd q(basis.size()), p(basis.size());
    for (int i = 0; i <= samples; ++i) {
      basis.rows(static_cast<double>(i) / samples, q, p);
      q_.row(i) = q.transpose();
      p_.row(i) = p.transpose();
    }
  }

  Eigen::MatrixXd q_, p_;
};

// The bracket's ends, proved in ball arithmetic where the proofs succeed (bracket_proof.hpp);
// where one fails, that end falls back to its floating-point value and proved is false.
struct Bracket {
  double lower = 0.0, upper = 0.0;  // s [m]
  bool proved = false;
  long long pieces = 0;
  std::string failure;
};

Bracket proved_bracket(const Problem& problem, const GeneralFormulation& f,
                       const Eigen::VectorXd& scaled_y, const GeneralInnerOutcome& last) {
  const int degree = f.basis().degree();
  const Eigen::VectorXd mu =
      last.mu.size() == f.node_count() ? last.mu : f.estimate_multipliers(last.y);
  const LowerEndProof low = prove_general_feasible(problem, degree, f.coefficients(scaled_y));
  const DualWitness witness = f.dual_witness(last.y, mu);
  const UpperEndProof up = prove_dual_bound(problem, degree, witness);
  Bracket b;
  b.lower = low.feasible ? low.distance : f.distance(scaled_y) * problem.c;
  b.upper = up.proved ? up.distance : f.estimated_dual_bound(witness) * problem.c;
  b.proved = low.feasible && up.proved;
  b.pieces = low.pieces;
  b.failure = low.failure;
  if (!up.proved) b.failure += (b.failure.empty() ? "" : "; ") + up.failure;
  return b;
}

// The bracket of the last point: below, the point scaled into certified feasibility; above,
// the dual with the solver's multipliers (or estimated ones). Fills every number of r, its
// message and status.
void finish_bracket(const Problem& problem, const GeneralFormulation& f,
                    const GeneralInnerOutcome& last, const GeneralMax& worst, double max_tolerance,
                    double bracket_tol, const std::string& exchange_note, MethodResult& r) {
  const double kappa = f.kappa();
  const double s = feasibility_scale(worst);
  const Eigen::VectorXd y = s * last.y;
  const GeneralMax scaled =
      certified_general_max(f.basis(), f.coefficients(y), kappa, max_tolerance);
  const Bracket b = proved_bracket(problem, f, y, last);
  r.lambda1 = r.lambda2 = std::numeric_limits<double>::quiet_NaN();
  r.s_max = b.lower;
  r.s_bracket = std::make_pair(b.lower, b.upper);
  r.proved = b.proved;
  r.max_accel_ratio = scaled.upper_ratio;
  r.max_accel_at = scaled.tau * problem.tf;
  r.end_velocity = 0.0;  // Q(1) = 0 by construction
  const double width = (b.upper - b.lower) / b.lower;
  r.message = fmt::format("degree {}: s in [{:.12g}, {:.12g}] m (width {:.2e}, scale {:.3e}); {}{}",
                          f.basis().degree(), b.lower, b.upper, width, 1.0 - s, last.message,
                          exchange_note);
  r.message += b.proved
                   ? fmt::format("; bracket proved in ball arithmetic ({} tau pieces)", b.pieces)
                   : "; " + std::string(bracket_not_proved) + b.failure;
  r.status = last.status;
  if (r.status == Status::ok && !(width <= bracket_tol)) {
    r.status = Status::failed;
    r.message += fmt::format("; bracket width {:.3e} > bracket_tol {:.1e}", width, bracket_tol);
  }
}

// One exchange on f from start: solve, certify, add the worst points, until the certified max
// is within the feasibility tolerance, the worst point is already a node, the solver gives no
// usable point or the rounds run out. f keeps the nodes it ends with.
struct ExchangeRun {
  GeneralInnerOutcome last;
  GeneralMax worst;
  long long rounds = 0, pieces = 0, iterations = 0, evaluations = 0;
  bool have_point = false;
  std::string note;
};

ExchangeRun run_exchange(GeneralFormulation& f, Eigen::VectorXd start, Eigen::VectorXd start_mu,
                         const GeneralInnerSolve& solve, const GeneralOptions& options,
                         double max_tolerance, SampledViolations& sampled) {
  ExchangeRun run;
  while (run.rounds < options.max_rounds) {
    ++run.rounds;
    run.last = solve(f, start, start_mu);
    run.iterations += run.last.iterations;
    run.evaluations += run.last.evaluations;
    if (!run.last.point_usable) break;
    run.have_point = true;
    run.worst =
        certified_general_max(f.basis(), f.coefficients(run.last.y), f.kappa(), max_tolerance);
    run.pieces += run.worst.pieces;
    if (run.worst.upper_ratio <= 1.0 + options.feasibility_tol) break;
    if (f.has_node(run.worst.tau)) {
      run.note = "; worst point already a node";
      break;
    }
    add_node_and_mirror(f, run.worst.tau);
    sampled.add_to(f, run.last.y, 1.0 + options.feasibility_tol);
    start = run.last.y;
    start_mu = Eigen::VectorXd::Zero(f.node_count());
    if (run.last.mu.size() <= start_mu.size()) start_mu.head(run.last.mu.size()) = run.last.mu;
  }
  return run;
}

}  // namespace

void check_general_case(const Problem& problem, int degree_option) {
  if (degree_option == 0 && problem.n > limits::general_degree_max) {
    throw InvalidInput(
        fmt::format("degree {} (the case's n): the general family takes {}..{}; "
                    "give the option degree",
                    problem.n, limits::general_degree_min, limits::general_degree_max));
  }
}

MethodResult solve_general(const Problem& problem, const GeneralOptions& options,
                           const GeneralInnerSolve& solve, const GeneralInnerSolve* seed) {
  try {
    validate(problem);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  try {
    check_general_case(problem, options.degree);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);
  }
  const int degree = options.degree == 0 ? problem.n : options.degree;
  const double kappa = arcverify::kappa(problem);
  // The certified maximum to a tenth of the feasibility tolerance (in h): tighter costs pieces
  // where h is nearly flat (high degree approaching the cruise), and buys nothing.
  const double max_tolerance = options.feasibility_tol / 10;
  const int nodes = options.nodes > 0 ? options.nodes : 4 * (degree - 2) + 9;
  GeneralFormulation f(degree, kappa, nodes);
  Eigen::VectorXd start = f.start(), start_mu;
  SampledViolations sampled;
  ExchangeRun seeded;
  std::string seed_note;
  if (seed) {
    seeded = run_exchange(f, start, start_mu, *seed, options, max_tolerance, sampled);
    if (seeded.have_point && seeded.last.status == Status::ok) {
      start = seeded.last.y;
      start_mu = f.estimate_multipliers(start);
      seed_note = fmt::format("; nodes and start from {} ({} rounds, {} evaluations)",
                              seeded.last.message, seeded.rounds, seeded.evaluations);
    } else {
      f = GeneralFormulation(degree, kappa, nodes);
      seed_note =
          fmt::format("; the seed gave no point ({}): from the uniform nodes", seeded.last.message);
    }
  }
  ExchangeRun run = run_exchange(f, start, start_mu, solve, options, max_tolerance, sampled);
  MethodResult r;
  r.iterations = run.iterations;
  r.evaluations = run.evaluations + seeded.evaluations;
  r.exchange_rounds = run.rounds + seeded.rounds;
  r.node_count = f.node_count();
  if (!run.have_point) {
    r.status = run.last.status == Status::ok ? Status::failed : run.last.status;
    r.message = run.last.message + seed_note;
    clear_numbers(r);
    return r;
  }
  const std::string note = fmt::format("{}{}; certified-max pieces {} in all", seed_note, run.note,
                                       run.pieces + seeded.pieces);
  finish_bracket(problem, f, run.last, run.worst, max_tolerance, options.bracket_tol, note, r);
  return r;
}

}  // namespace arcverify::detail

#pragma once
// The run record of one method on one case (docs/design.md §4.3): what the method found, built from
// the solver's mathematics by the method's runner, and how the run went (status, message,
// options, wall time, a candidate's claim). Only the methods' runners and run_method fill it.
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "arcverify/solver/active_bound.hpp"
#include "arcverify/solver/derived.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

enum class Status {
  ok,          // the method reached its own convergence test
  failed,      // the method stopped without converging (limit, error, roundoff)
  infeasible,  // the method reports (or its point is) infeasible
  timeout,     // the method passed its time limit
  crashed,     // the method's process died
  invalid,     // the input was outside the method's domain
  missing,     // no result on disk: the sweep never finished this (case, method)
};
std::string_view to_string(Status status);
std::optional<Status> status_from_string(std::string_view text);

inline std::ostream& operator<<(std::ostream& out, Status s) {
  return out << to_string(s);
}

// An option a method used, echoed in every result.
using OptionValue = std::variant<long long, double, std::string>;
using Options = std::vector<std::pair<std::string, OptionValue>>;

struct MethodResult {
  std::string method;
  Status status = Status::failed;
  std::string message;
  double lambda1 = 0.0;  // [rad/s^n]
  double lambda2 = 0.0;  // [rad/s^(n-1)]
  double s_max = 0.0;    // distance s(t_f) [m]
  ActiveBound active_bound = ActiveBound::unknown;
  double max_accel_ratio = 0.0;  // certified max over [0, t_f] of |a|/Phi [-]
  double max_accel_at = 0.0;     // where it is reached [s]
  double end_velocity = 0.0;     // v(t_f) [m/s]
  long long iterations = 0;      // the method's own iterations (0 for closed forms)
  long long evaluations = 0;     // function evaluations
  double wall_time_s = 0.0;      // [s]
  Options options;               // every option the method used
  std::optional<std::pair<double, double>> lambda2_interval;  // certified only [rad/s^(n-1)]
  // certified: the interval, general polynomials: both ends of the bracket, proved in ball
  // arithmetic (true), or resting on the rounding model (false; the message says why the proof
  // failed).
  std::optional<bool> proved;
  std::optional<double> example_s_max;       // paper_printed only: printed example's s(t_f) [m]
  std::optional<long long> exchange_rounds;  // optimizers: solves of the exchange method
  std::optional<long long> node_count;       // optimizers: final number of tau nodes
  // The best-possible methods: [certified lower, upper] of the distance of their problem [m].
  std::optional<std::pair<double, double>> s_bracket;
  // External candidates: the s_max the candidate claimed [m]; s_max is recomputed from its
  // coefficients, and a claim that disagrees is a flag of kind `claim`.
  std::optional<double> claimed_s_max;
};

// Where a proof failed (proved false), the message says why after one of these: written by the
// methods, read by the comparison for its unproved flag's detail.
inline constexpr std::string_view interval_not_proved = "interval not proved: ";
inline constexpr std::string_view bracket_not_proved = "bracket not proved: ";

// Marks every number of a result as absent (NaN, null in JSON): for a method that produced no
// point (invalid input, a crash, a timeout, a solver that wrote nothing).
inline void clear_numbers(MethodResult& r) {
  r.lambda1 = r.lambda2 = r.s_max = std::numeric_limits<double>::quiet_NaN();
  r.max_accel_ratio = r.max_accel_at = r.end_velocity = std::numeric_limits<double>::quiet_NaN();
}

// The derived fields (s_max, the certified max |a|/Phi and where, v(t_f)) from `derived`.
void set_derived(MethodResult& result, const Derived& derived);
// From result.lambda1 and result.lambda2: what every method derives the same way, so that no
// method judges itself.
void fill_derived(const Problem& problem, MethodResult& result);

// A result for input outside the domain: status invalid, the message, every number absent.
MethodResult invalid_result(const std::string& method, const InvalidInput& error);

}  // namespace arcverify

// The comparison's checks pinned at their tolerances (docs/design.md §5): for every method
// of the catalogue that has a tolerance, and every check with a tolerance of its own, an error
// planted at 2x the tolerance is flagged and one at 0.5x is not. The table is the catalogue and
// the tolerance headers themselves, so a new method or tolerance gets its test. Then the
// registry's semantics: each match key narrows, an entry that matches nothing is stale. Every
// comparison here is made twice, by `compare` and by the judgement of a few cases
// (case_judgement.hpp), which must raise the same flags (flags_of).
#define BOOST_TEST_MODULE compare
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "arcverify/compare/case_judgement.hpp"
#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/compare/rows_on_disk.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/physical_limit.hpp"
#include "order_statistics.hpp"
#include "test_support.hpp"

using namespace arcverify;

namespace {

// The paper's example at n = 4 (kappa = 25) and two cases of equal (n, kappa).
const Problem example{4, 5.0, 1.0, 1.0};
const Problem same_kappa[] = {{4, 5.0, 1.0, 1.0}, {4, 2.5, 4.0, 1.0}, {4, 1.0, 25.0, 1.0}};

MethodResult reference_of(const Problem& p) {
  static std::map<std::string, MethodResult> cache;
  auto [it, fresh] = cache.try_emplace(case_id(p));
  if (fresh) it->second = run_method(*find_method(reference_method()), p, {});
  BOOST_TEST_REQUIRE(it->second.status == Status::ok);
  return it->second;
}

// `method`'s row for p: the reference's numbers exactly (no check can fire on it).
ResultRow exact_row(const Problem& p, const std::string& method) {
  MethodResult r = reference_of(p);
  r.method = method;
  r.lambda2_interval.reset();
  return {case_id(p), p, r};
}

bool same_number(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

// The judgement of a few cases against compare on the same rows: compare's flags but
// consistency (which compares cases), field by field in the same order, and each row's errors.
void require_same_judgement(const std::vector<ResultRow>& rows, const Comparison& cmp,
                            const CaseJudgement& judged) {
  std::vector<const Flag*> expected;
  for (const auto& f : cmp.flags) {
    if (f.kind != CheckKind::consistency) expected.push_back(&f);
  }
  BOOST_TEST_REQUIRE(judged.flags.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Flag &a = *expected[i], &b = judged.flags[i];
    BOOST_TEST_CONTEXT("flag " << i << ": compare's " << a.method << " " << check_name(a.kind)
                               << " " << a.detail << ", the judgement's " << b.method << " "
                               << check_name(b.kind) << " " << b.detail) {
      BOOST_TEST((a.case_id == b.case_id && a.method == b.method && a.kind == b.kind &&
                  a.detail == b.detail && a.row == b.row && a.known_id == b.known_id &&
                  a.known_reason == b.known_reason && a.over_bound == b.over_bound));
      BOOST_TEST(same_number(a.size, b.size));
      BOOST_TEST(same_number(a.tolerance, b.tolerance));
    }
  }
  const bool consistency = expected.size() != cmp.flags.size();
  std::size_t i = 0;
  for (const auto& row : cmp.rows) {
    const RowErrors &a = row.errors, &b = judged.errors.at(i);
    BOOST_TEST_CONTEXT("row " << i << " " << rows[i].result.method) {
      BOOST_TEST(
          (same_number(a.s_max_rel, b.s_max_rel) && same_number(a.lambda1_rel, b.lambda1_rel) &&
           same_number(a.lambda2_rel, b.lambda2_rel) && same_number(a.violation, b.violation) &&
           same_number(a.end_velocity_rel, b.end_velocity_rel)));
      if (!consistency) BOOST_TEST((a.flags == b.flags && a.new_flags == b.new_flags));
    }
    ++i;
  }
  BOOST_TEST(i == rows.size());
  if (!consistency) {
    BOOST_TEST(judged.new_flags == cmp.new_flags);
    BOOST_TEST(judged.known_flags == cmp.known_flags);
  }
}

std::vector<Flag> flags_of(const std::vector<ResultRow>& rows,
                           const ToleranceOverrides& overrides = {}) {
  Comparison cmp = compare(rows, overrides, {});
  require_same_judgement(rows, cmp, judge_rows(rows, overrides, {}));
  return std::move(cmp.flags);
}

// The kinds some test below saw raised: the last test requires every kind of the table.
std::set<std::string>& raised_kinds() {
  static std::set<std::string> kinds;
  return kinds;
}

bool flagged(const std::vector<Flag>& flags, const std::string& method, const std::string& kind) {
  for (const auto& f : flags) {
    if (f.method == method && check_name(f.kind) == kind) {
      raised_kinds().insert(kind);
      return true;
    }
  }
  return false;
}

CheckKind kind_named(const std::string& name) {
  for (const auto& c : check_table()) {
    if (c.name == name) return c.kind;
  }
  BOOST_FAIL("no check named " + name);
  return CheckKind::status;
}

struct Planted {
  const char* kind;
  // Plants an error of `size` (in the unit the check compares) into the row.
  void (*plant)(MethodResult& r, const Problem& p, double size);
  double (*tolerance)(const MethodTolerance& t);
};

const Planted per_method_checks[] = {
    {"s_max_error", [](MethodResult& r, const Problem&, double e) { r.s_max *= 1 + e; },
     [](const MethodTolerance& t) { return t.s_max_rel; }},
    {"lambda1_error", [](MethodResult& r, const Problem&, double e) { r.lambda1 *= 1 + e; },
     [](const MethodTolerance& t) { return t.s_max_rel; }},
    {"lambda2_error", [](MethodResult& r, const Problem&, double e) { r.lambda2 *= 1 + e; },
     [](const MethodTolerance& t) { return t.s_max_rel; }},
    {"infeasible", [](MethodResult& r, const Problem&, double e) { r.max_accel_ratio = 1 + e; },
     [](const MethodTolerance& t) { return t.feasibility; }},
    {"end_velocity",
     [](MethodResult& r, const Problem& p, double e) { r.end_velocity = e * r.s_max / p.tf; },
     [](const MethodTolerance&) { return check_tol::end_velocity_rel; }},
};

// Every method compared against the reference with a tolerance of its own.
std::vector<std::string> checked_methods() {
  std::vector<std::string> out;
  for (const auto& m : all_methods()) {
    // The bound methods answer other problems: the bound checks' own tests below.
    if (m.tolerance && m.role != MethodRole::reference && m.role != MethodRole::bound) {
      out.push_back(m.name);
    }
  }
  return out;
}

// The planted check fires at 2x and is quiet at 0.5x of `tolerance` on `method`'s row.
void check_boundary(const std::string& method, const Planted& check, double tolerance,
                    const ToleranceOverrides& overrides = {}) {
  for (const double factor : {2.0, 0.5}) {
    ResultRow row = exact_row(example, method);
    check.plant(row.result, example, factor * tolerance);
    const auto flags = flags_of({exact_row(example, reference_method()), row}, overrides);
    BOOST_TEST_CONTEXT(method << " " << check.kind << " at " << factor << " x " << tolerance) {
      BOOST_TEST(flagged(flags, method, check.kind) == (factor > 1));
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_method_tolerance_fires_at_2x_and_not_at_half) {
  BOOST_TEST_REQUIRE(checked_methods().size() >= 7u);  // closed_form and the six optimizers
  for (const auto& method : checked_methods()) {
    const MethodTolerance t = effective_tolerance(method, {});
    BOOST_TEST_REQUIRE(t.s_max_rel > 0);
    BOOST_TEST_REQUIRE(t.feasibility > 0);
    for (const auto& check : per_method_checks) {
      check_boundary(method, check, check.tolerance(t));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_grid_tolerance_override_moves_the_boundary) {
  const ToleranceOverrides overrides{{"ipopt", {3e-5, 7e-6}}};
  check_boundary("ipopt", per_method_checks[0], 3e-5, overrides);
  check_boundary("ipopt", per_method_checks[3], 7e-6, overrides);
}

BOOST_AUTO_TEST_CASE(consistency_fires_at_2x_its_tolerance_and_not_at_half) {
  // Three cases of equal (n, kappa), one off by `factor` x the tolerance: the median is the
  // other two, so the spread is the planted error itself.
  std::vector<std::string> methods = checked_methods();
  methods.push_back(reference_method());
  for (const auto& method : methods) {
    const auto role = role_of(method);
    const bool exact = role == MethodRole::subject || role == MethodRole::reference;
    const double tolerance =
        exact ? check_tol::consistency_exact
              : check_tol::consistency_optimizer_factor * effective_tolerance(method, {}).s_max_rel;
    for (const double factor : {2.0, 0.5}) {
      std::vector<ResultRow> rows;
      for (const auto& p : same_kappa) rows.push_back(exact_row(p, method));
      rows.back().result.lambda2 *= 1 + factor * tolerance;
      if (method != reference_method()) {
        for (const auto& p : same_kappa) rows.push_back(exact_row(p, reference_method()));
      }
      BOOST_TEST_CONTEXT(method << " consistency at " << factor << " x " << tolerance) {
        BOOST_TEST(flagged(flags_of(rows), method, "consistency") == (factor > 1));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(status_reference_unproved_and_active_bound_fire_exactly_when_they_should) {
  const std::string& ref = reference_method();
  ResultRow failed = exact_row(example, "ipopt");
  failed.result.status = Status::failed;
  BOOST_TEST(flagged(flags_of({exact_row(example, ref), failed}), "ipopt", "status"));
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref), exact_row(example, "ipopt")}), "ipopt",
                      "status"));

  // A reference whose interval the ball-arithmetic proof could not establish is flagged.
  ResultRow unproved = exact_row(example, ref);
  unproved.result.proved = false;
  unproved.result.message = "...; interval not proved: lower end: infeasible at tau = 0.5";
  const auto unproved_flags = flags_of({unproved});
  BOOST_TEST(flagged(unproved_flags, ref, "unproved"));
  BOOST_TEST(unproved_flags.front().detail == "lower end: infeasible at tau = 0.5");
  unproved.result.proved = true;
  BOOST_TEST(!flagged(flags_of({unproved}), ref, "unproved"));
  // So is a general polynomial's bracket (role bound) that was not proved, and only then.
  ResultRow bracket = exact_row(example, "general_poly");
  bracket.result.s_bracket = std::make_pair(bracket.result.s_max, bracket.result.s_max * 1.01);
  bracket.result.proved = false;
  bracket.result.message = "degree 5: ...; bracket not proved: upper end: not positive definite";
  const auto bracket_flags = flags_of({exact_row(example, ref), bracket});
  BOOST_TEST(flagged(bracket_flags, "general_poly", "unproved"));
  for (const auto& f : bracket_flags) {
    if (f.method == "general_poly" && f.kind == CheckKind::unproved) {
      BOOST_TEST(f.detail == "upper end: not positive definite");
    }
  }
  bracket.result.proved = true;
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref), bracket}), "general_poly", "unproved"));

  ResultRow broken_reference = exact_row(example, ref);
  broken_reference.result.status = Status::failed;
  BOOST_TEST(flagged(flags_of({broken_reference}), ref, "reference"));
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref)}), ref, "reference"));

  // The subject naming another binding constraint than the reference is flagged; "both" never.
  const ActiveBound bound = reference_of(example).active_bound;
  BOOST_TEST_REQUIRE(
      (bound == ActiveBound::velocity_peak || bound == ActiveBound::end_deceleration));
  ResultRow other = exact_row(example, "closed_form");
  other.result.active_bound = bound == ActiveBound::velocity_peak ? ActiveBound::end_deceleration
                                                                  : ActiveBound::velocity_peak;
  BOOST_TEST(flagged(flags_of({exact_row(example, ref), other}), "closed_form", "active_bound"));
  other.result.active_bound = ActiveBound::both;
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref), other}), "closed_form", "active_bound"));
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref), exact_row(example, "closed_form")}),
                      "closed_form", "active_bound"));
}

namespace {

Flag flag(const std::string& method, const std::string& kind, const std::string& detail,
          const Problem& problem = example) {
  Flag f;
  f.method = method;
  f.kind = kind_named(kind);
  f.detail = detail;
  f.problem = problem;
  return f;
}

// `count` status flags of ipopt against an entry with the given bound; how many stay known.
long long known_of(long long count, std::optional<long long> max_count,
                   std::optional<double> max_share, long long results) {
  KnownFinding k;
  k.id = "bounded";
  k.kind = "status";
  k.max_count = max_count;
  k.max_share = max_share;
  std::vector<KnownFinding> registry{k};
  std::vector<Flag> flags(static_cast<std::size_t>(count), flag("ipopt", "status", "x"));
  const long long known = mark_known(flags, registry, {{"ipopt", results}});
  BOOST_TEST(registry[0].matched == known);
  BOOST_TEST(registry[0].exceeded == count - known);
  for (std::size_t i = 0; i < flags.size(); ++i) {
    BOOST_TEST(flags[i].over_bound == (static_cast<long long>(i) < known ? "" : "bounded"));
  }
  return known;
}

}  // namespace

BOOST_AUTO_TEST_CASE(each_registry_key_narrows_the_match) {
  KnownFinding k;
  k.id = "ipopt-iterations";
  k.reason = "test";
  k.method = "ipopt";
  k.kind = "status";
  k.detail_contains = "Maximum_Iterations";
  const Flag hit = flag("ipopt", "status", "failed: Maximum_Iterations_Exceeded");
  BOOST_TEST(matches(k, hit));
  BOOST_TEST(!matches(k, flag("nlopt_slsqp", "status", hit.detail)));       // method narrows
  BOOST_TEST(!matches(k, flag("ipopt", "s_max_error", hit.detail)));        // kind narrows
  BOOST_TEST(!matches(k, flag("ipopt", "status", "failed: Restoration")));  // detail_contains
  KnownFinding exact = k;
  exact.detail_contains.clear();
  exact.detail = "failed: Maximum_Iterations_Exceeded";
  BOOST_TEST(matches(exact, hit));
  BOOST_TEST(!matches(exact, flag("ipopt", "status", hit.detail + " (again)")));  // detail exact
  KnownFinding any_method = k;
  any_method.method.clear();  // an empty key matches anything
  BOOST_TEST(matches(any_method, flag("nlopt_slsqp", "status", hit.detail)));
}

BOOST_AUTO_TEST_CASE(the_first_matching_entry_counts_and_an_unmatched_one_is_stale) {
  KnownFinding first, second, stale;
  first.id = "first";
  first.kind = "status";
  first.method = "ipopt";
  second.id = "second";
  second.kind = "status";
  stale.id = "stale";
  stale.kind = "erratum";
  std::vector<KnownFinding> registry{first, second, stale};
  std::vector<Flag> flags{flag("ipopt", "status", "a"), flag("nlopt_mma", "status", "b"),
                          flag("ipopt", "s_max_error", "")};
  BOOST_TEST(mark_known(flags, registry, {}) == 2);
  BOOST_TEST(flags[0].known_id == "first");
  BOOST_TEST(flags[1].known_id == "second");
  BOOST_TEST(!flags[2].known());
  BOOST_TEST(registry[0].matched == 1);
  BOOST_TEST(registry[1].matched == 1);
  BOOST_TEST(registry[2].matched == 0);  // stale: the report lists it
}

// The boundary tests above follow the headers; this pins the headers to the values
// docs/reference.md documents, so that a tolerance changes only on purpose (the test, the
// generated docs and the header together).
BOOST_AUTO_TEST_CASE(the_tolerances_are_the_documented_ones) {
  const std::map<std::string, MethodTolerance> documented{
      {"closed_form", {1e-12, 1e-12}},  {"ipopt", {1e-8, 1e-9}},
      {"nlopt_slsqp", {1e-8, 1e-9}},    {"nlopt_cobyla", {1e-7, 1e-8}},
      {"nlopt_mma", {1e-7, 1e-7}},      {"nlopt_auglag", {1e-7, 1e-8}},
      {"nlopt_isres", {1e-2, 1e-6}},    {"certified", {1e-12, 1e-12}},
      {"general_poly", {1e-6, 1e-9}},   {"general_poly_slsqp", {1e-6, 1e-9}},
      {"physical_limit", {1e-12, 0.0}}, {"limit_transcription", {1e-12, 0.0}}};
  for (const auto& m : all_methods()) {
    if (!m.tolerance) continue;
    BOOST_TEST_CONTEXT(m.name) {
      BOOST_TEST_REQUIRE(documented.count(m.name) == 1u);
      BOOST_TEST(m.tolerance->s_max_rel == documented.at(m.name).s_max_rel);
      BOOST_TEST(m.tolerance->feasibility == documented.at(m.name).feasibility);
    }
  }
  BOOST_TEST(check_tol::end_velocity_rel == 1e-9);
  BOOST_TEST(check_tol::consistency_exact == 1e-12);
  BOOST_TEST(check_tol::consistency_optimizer_factor == 2.0);
  BOOST_TEST(check_tol::bound_rounding == 1e-12);
  BOOST_TEST(check_tol::transcription_gap_factor == 2.0);
}

// The bound checks (docs/design.md §5) at their boundaries, on the paper's example at n = 4: the
// two-term optimum (the reference), the limit and two general brackets, planted.
namespace {

ResultRow bound_row(const std::string& method, double lower, double upper) {
  MethodResult r = reference_of(example);
  r.method = method;
  r.lambda2_interval.reset();
  r.lambda1 = r.lambda2 = NAN;
  r.max_accel_ratio = 1.0;
  r.end_velocity = 0.0;
  r.s_max = lower;
  r.s_bracket = std::make_pair(lower, upper);
  return {case_id(example), example, r};
}

std::vector<ResultRow> bound_rows(double general_lower, double general_upper) {
  const double limit = run_method(*find_method("physical_limit"), example, {}).s_max;
  return {exact_row(example, reference_method()), bound_row("physical_limit", limit, limit),
          bound_row("general_poly", general_lower, general_upper)};
}

}  // namespace

// The limit's feasibility comes from its own trajectory (limit_max_accel_ratio): the shipped
// record has |a|/Phi = 1 exactly, and the same trajectory with w and u scaled by 1 + 4 eps
// (|a|/Phi = 1 + 4 eps at tau = 0, where w = 0 and u = s kappa) is flagged infeasible at the
// limit's feasibility tolerance, 0.
BOOST_AUTO_TEST_CASE(the_limit_is_judged_by_its_own_trajectory) {
  const MethodResult shipped = run_method(*find_method("physical_limit"), example, {});
  BOOST_TEST(shipped.max_accel_ratio == 1.0);
  const double k = kappa(example);
  const LimitTrajectory trajectory(k);
  for (const double scale : {1.0, 1.0 + 4 * DBL_EPSILON}) {
    const auto scaled = [&](double tau) {
      LimitState s = trajectory.at(tau);
      s.w *= scale;
      s.u *= scale;
      return s;
    };
    ResultRow row = bound_row("physical_limit", shipped.s_max, shipped.s_max);
    row.result.max_accel_ratio = limit_max_accel_ratio(scaled, k, trajectory.accel_end()).ratio;
    BOOST_TEST_CONTEXT("trajectory scaled by " << scale) {
      BOOST_TEST(flagged(flags_of({exact_row(example, reference_method()), row}), "physical_limit",
                         "infeasible") == (scale > 1.0));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_general_result_above_the_limit_is_caught_at_its_tolerance) {
  const double limit = run_method(*find_method("physical_limit"), example, {}).s_max;
  BOOST_TEST(std::abs(limit - 3.9487387725027768) <= 4 * 3.9487387725027768 * 2.3e-16);
  for (const double factor : {2.0, 0.5}) {
    const double lower = limit * (1 + factor * check_tol::bound_rounding);
    BOOST_TEST_CONTEXT("lower end at limit x (1 + " << factor << " x bound_rounding)") {
      BOOST_TEST(flagged(flags_of(bound_rows(lower, 2 * limit)), "general_poly", "above_limit") ==
                 (factor > 1));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_general_result_below_the_two_term_optimum_is_caught_at_its_tolerance) {
  const double two = reference_of(example).s_max;  // 2.0833 m
  const double tolerance = effective_tolerance("general_poly", {}).s_max_rel;
  for (const double factor : {2.0, 0.5}) {
    BOOST_TEST_CONTEXT("lower end at two-term x (1 - " << factor << " x tolerance)") {
      const auto flags = flags_of(bound_rows(two * (1 - factor * tolerance), 3.0));
      BOOST_TEST(flagged(flags, "general_poly", "below_two_term") == (factor > 1));
    }
    BOOST_TEST_CONTEXT("upper end at two-term x (1 - " << factor << " x bound_rounding)") {
      const double upper = two * (1 - factor * check_tol::bound_rounding);
      const auto flags = flags_of(bound_rows(upper * (1 - 1e-15), upper));
      BOOST_TEST(flagged(flags, "general_poly", "below_two_term") == (factor > 1));
    }
  }
}

BOOST_AUTO_TEST_CASE(two_general_brackets_apart_are_caught_at_their_tolerance) {
  for (const double factor : {2.0, 0.5}) {
    auto rows = bound_rows(3.0, 3.1);
    const double lower = 3.1 * (1 + factor * check_tol::bound_rounding) + 0.0;
    rows.push_back(bound_row("general_poly_slsqp", lower, 3.2));
    BOOST_TEST_CONTEXT("gap " << factor << " x bound_rounding") {
      BOOST_TEST(flagged(flags_of(rows), "general_poly_slsqp", "brackets_apart") == (factor > 1));
    }
  }
}

// The two-term optimum above the physical limit is a contradiction the limit's row carries: a
// limit set just below the reference's s_max by 2x bound_rounding is flagged, by 0.5x it is not.
BOOST_AUTO_TEST_CASE(the_two_term_optimum_above_the_limit_is_caught_at_its_tolerance) {
  const ResultRow reference = exact_row(example, reference_method());
  for (const double factor : {2.0, 0.5}) {
    const double limit = reference.result.s_max / (1 + factor * check_tol::bound_rounding);
    BOOST_TEST_CONTEXT("two-term above the limit by " << factor << " x bound_rounding") {
      BOOST_TEST(flagged(flags_of({reference, bound_row("physical_limit", limit, limit)}),
                         "physical_limit", "above_limit") == (factor > 1));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_transcription_above_the_limit_or_too_far_below_is_caught_at_its_tolerance) {
  const double limit = run_method(*find_method("physical_limit"), example, {}).s_max;
  auto transcription = [&](double s) {
    ResultRow row = bound_row("limit_transcription", s, s);
    row.result.s_bracket.reset();
    row.result.options = {{"intervals", 200LL}};
    return row;
  };
  const double allowed = check_tol::transcription_gap_factor / 200;
  for (const double factor : {2.0, 0.5}) {
    auto above = bound_rows(3.0, 3.1);
    above.push_back(transcription(limit * (1 + factor * check_tol::bound_rounding)));
    BOOST_TEST_CONTEXT("above the limit by " << factor << " x bound_rounding") {
      BOOST_TEST(flagged(flags_of(above), "limit_transcription", "above_limit") == (factor > 1));
    }
    auto below = bound_rows(3.0, 3.1);
    below.push_back(transcription(limit * (1 - factor * allowed)));
    BOOST_TEST_CONTEXT("below the limit by " << factor << " x the gap allowed at N = 200") {
      BOOST_TEST(flagged(flags_of(below), "limit_transcription", "transcription_gap") ==
                 (factor > 1));
    }
  }
}

// Bounded known findings (docs/design.md §5), each at its boundary: at the bound every flag is
// known; one past it, that one is new.
BOOST_AUTO_TEST_CASE(a_known_finding_past_its_max_count_makes_the_excess_new) {
  BOOST_TEST(known_of(5, 5, std::nullopt, 100) == 5);
  BOOST_TEST(known_of(6, 5, std::nullopt, 100) == 5);
  BOOST_TEST(known_of(0, 0, std::nullopt, 100) == 0);
  BOOST_TEST(known_of(1, 0, std::nullopt, 100) == 0);
  BOOST_TEST(known_of(7, std::nullopt, std::nullopt, 100) == 7);  // unbounded
}

BOOST_AUTO_TEST_CASE(a_known_finding_past_its_max_share_makes_the_excess_new) {
  BOOST_TEST(known_of(35, std::nullopt, 0.35, 100) == 35);  // 35 % of 100 results
  BOOST_TEST(known_of(36, std::nullopt, 0.35, 100) == 35);
  // max_count is a floor for small grids: 35 % of 10 is 3, the floor 5 allows 5.
  BOOST_TEST(known_of(5, 5, 0.35, 10) == 5);
  BOOST_TEST(known_of(6, 5, 0.35, 10) == 5);
  BOOST_TEST(known_of(40, 5, 0.35, 100) == 35);
}

BOOST_AUTO_TEST_CASE(a_flag_outside_a_findings_where_is_not_matched_by_it) {
  KnownFinding k;
  k.id = "near-switch-n4";
  k.kind = "status";
  k.where.n = std::make_pair(4.0, 5.0);
  k.where.near_switch = 1e-3;
  const double ks = switch_kappa(4);
  // kappa = phi tf^2 / c with tf = 1, c = 1.
  auto at = [](int n, double kappa) { return Problem{n, 1.0, kappa, 1.0}; };
  std::vector<Flag> flags{flag("ipopt", "status", "", at(4, ks * (1 + 0.5e-3))),
                          flag("ipopt", "status", "", at(4, ks * (1 + 2e-3))),
                          flag("ipopt", "status", "", at(3, switch_kappa(3))),
                          flag("ipopt", "status", "", at(5, switch_kappa(5) * (1 - 0.9e-3)))};
  std::vector<KnownFinding> registry{k};
  BOOST_TEST(mark_known(flags, registry, {}) == 2);
  BOOST_TEST(flags[0].known());
  BOOST_TEST(!flags[1].known());  // 2e-3 from the switch: past near_switch
  BOOST_TEST(!flags[2].known());  // n = 3: outside [4, 5]
  BOOST_TEST(flags[3].known());
  BOOST_TEST(flags[1].over_bound.empty());  // not matched at all, so not over a bound
}

// The report's rows live on disk (rows_on_disk.hpp): what comes back must be what went in, every
// field, doubles bit for bit, across the reader's buffer boundaries and with two readers at once.
BOOST_AUTO_TEST_CASE(rows_come_back_from_disk_bit_for_bit) {
  std::vector<ResultRow> rows;
  for (const auto& name : {"closed_form", "certified", "nlopt_slsqp", "general_poly_slsqp"}) {
    rows.push_back({case_id(example), example, run_method(*find_method(name), example, {})});
  }
  MethodResult r;
  r.method = "m";
  r.status = Status::timeout;
  r.message = std::string(3000, 'x') + " quote \" newline \n unicode \xc3\xa9";
  r.lambda1 = -0.0, r.lambda2 = 1e15, r.s_max = NAN;
  r.max_accel_ratio = 1e-4, r.max_accel_at = 1e-5, r.end_velocity = -INFINITY;
  r.iterations = -3, r.evaluations = 1LL << 40, r.wall_time_s = INFINITY;
  r.options = {{"int", 7LL}, {"double", 0.5}, {"text", std::string("a\"b")}, {"empty", ""}};
  r.lambda2_interval = std::pair{1.5e-300, 1.5e300};
  r.s_bracket = std::pair{3.5, 4.0};
  r.proved = false, r.example_s_max = 123456.789, r.claimed_s_max = -2.5e-7;
  r.exchange_rounds = 2, r.node_count = 17;
  rows.push_back({"n4_tf2_phi45.5625455625_c4", {4, 2, 45.5625455625, 4}, r});
  const RowErrors planted{-0.0, NAN, INFINITY, 1e-300, 5e-324, 3, 2};
  RowsOnDisk stored;
  const std::size_t count = 2000;  // about 7 MB: several of the reader's 1 MiB buffers
  for (std::size_t i = 0; i < count; ++i) stored.append(rows[i % rows.size()], planted);
  stored.flush();
  BOOST_TEST(stored.size() == count);
  RowsOnDisk::Reader first(stored), second(stored);
  ComparedRow a, b;
  for (std::size_t i = 0; i < count; ++i) {
    BOOST_TEST_REQUIRE(first.next(a));
    const auto& in = rows[i % rows.size()];
    BOOST_TEST(result_line(a.case_id, a.problem, a.result).dump() ==
               result_line(in.case_id, in.problem, in.result).dump());
    BOOST_TEST(std::memcmp(&a.problem, &in.problem, sizeof a.problem) == 0);
    BOOST_TEST(std::memcmp(&a.errors, &planted, sizeof planted) == 0);
    if (i % 3 == 0) {  // the second reader a step behind, at its own pace
      BOOST_TEST_REQUIRE(second.next(b));
      BOOST_TEST(b.case_id == rows[(i / 3) % rows.size()].case_id);
    }
  }
  BOOST_TEST(!first.next(a));
  // Errors rewritten in place, every 7th record: a fresh reader sees them, and nothing else moved.
  const RowErrors judged{1.0, 2.0, NAN, -1e-9, 0.0, 1, 0};
  RowsOnDisk::Reader rewriter(stored);
  for (std::size_t i = 0; rewriter.next(a); ++i) {
    if (i % 7 == 0) stored.rewrite_errors(rewriter.record_end(), judged);
  }
  RowsOnDisk::Reader again(stored);
  for (std::size_t i = 0; i < count; ++i) {
    BOOST_TEST_REQUIRE(again.next(a));
    const RowErrors& expected = i % 7 == 0 ? judged : planted;
    BOOST_TEST(std::memcmp(&a.errors, &expected, sizeof expected) == 0, "row " << i);
    BOOST_TEST(a.case_id == rows[i % rows.size()].case_id, "row " << i);
  }
  BOOST_TEST(!again.next(a));
}

BOOST_AUTO_TEST_CASE(the_comparison_rows_come_in_order_with_their_errors_and_flag_counts) {
  std::vector<ResultRow> rows;
  for (const auto& p : same_kappa) {
    rows.push_back(exact_row(p, reference_method()));
    rows.push_back(exact_row(p, "nlopt_slsqp"));
  }
  const double tolerance = effective_tolerance("nlopt_slsqp", {}).s_max_rel;
  rows[3].result.s_max *= 1 + 4 * tolerance;  // the second case's nlopt_slsqp: one s_max_error
  const Comparison cmp = compare(rows, {}, {});
  BOOST_TEST(cmp.rows.size() == rows.size());
  for (int pass = 0; pass < 2; ++pass) {  // the rows can be read again
    std::size_t i = 0;
    for (const auto& row : cmp.rows) {
      BOOST_TEST_REQUIRE(i < rows.size());
      BOOST_TEST(row.case_id == rows[i].case_id);
      BOOST_TEST(row.result.method == rows[i].result.method);
      const double expected =
          i == 3 ? std::abs(rows[3].result.s_max - rows[2].result.s_max) / rows[2].result.s_max
                 : 0.0;
      BOOST_TEST(row.errors.s_max_rel == expected, "row " << i);
      BOOST_TEST(row.errors.flags == (i == 3 ? 1 : 0), "row " << i);
      BOOST_TEST(row.errors.new_flags == (i == 3 ? 1 : 0), "row " << i);
      ++i;
    }
    BOOST_TEST(i == rows.size());
  }
  BOOST_TEST_REQUIRE(cmp.flags.size() == 1u);
  BOOST_TEST(cmp.flags[0].row == 3u);
  BOOST_TEST(check_name(cmp.flags[0].kind) == "s_max_error");
}

BOOST_AUTO_TEST_CASE(the_intake_knows_each_case_and_method_and_refuses_none_silently) {
  ResultIntake intake;
  const ResultRow row = exact_row(example, reference_method());
  BOOST_TEST(!intake.has(row.case_id, reference_method()));
  BOOST_TEST(intake.add(row));
  BOOST_TEST(intake.has(row.case_id, reference_method()));
  BOOST_TEST(!intake.has(row.case_id, "nlopt_slsqp"));
  BOOST_TEST(!intake.has("another case", reference_method()));
  BOOST_TEST(!intake.add(row));   // a repeat: the caller decides (the report refuses the file)
  for (int m = 0; m < 70; ++m) {  // past the 64 methods that fit a case's bits
    ResultRow other = row;
    other.result.method = "candidate_" + std::to_string(m);
    BOOST_TEST(intake.add(other), m);
    BOOST_TEST(!intake.add(other), m);
    BOOST_TEST(intake.has(row.case_id, other.result.method), m);
  }
  BOOST_TEST(!intake.has(row.case_id, "candidate_70"));
  BOOST_TEST(intake.size() == 2u + 140u);
}

BOOST_AUTO_TEST_CASE(
    rows_on_disk_without_a_writable_temporary_directory_says_where_and_what_to_do) {
  const char* before = std::getenv("TMPDIR");
  const std::string saved = before ? before : "";
  setenv("TMPDIR", "/nonexistent/arcverify-tmp", 1);
  try {
    RowsOnDisk stored;
    BOOST_ERROR("made its file in a directory that does not exist");
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("/nonexistent/arcverify-tmp") != std::string::npos, what);
    BOOST_TEST(what.find("TMPDIR") != std::string::npos, what);
  }
  before ? setenv("TMPDIR", saved.c_str(), 1) : unsetenv("TMPDIR");
}

namespace {

// The values at `ranks` by OrderStatistics, against a sort; returns the passes it took after
// the first.
int passes_and_check(const std::vector<double>& values, const std::vector<std::uint64_t>& ranks) {
  detail::OrderStatistics s;
  for (double v : values) s.count(v);
  std::vector<double> sorted;
  for (double v : values) {
    if (!std::isnan(v)) sorted.push_back(v);
  }
  std::sort(sorted.begin(), sorted.end());
  BOOST_TEST_REQUIRE(s.size() == sorted.size());
  for (auto r : ranks) s.want(r);
  int passes = 0;
  while (!s.done()) {
    for (auto it = values.rbegin(); it != values.rend(); ++it) s.see(*it);  // any order
    s.end_pass();
    ++passes;
    BOOST_TEST_REQUIRE(passes <= 4);
  }
  for (auto r : ranks) {
    const double got = s.value(r), want = sorted[r];
    BOOST_TEST(std::memcmp(&got, &want, sizeof got) == 0,
               "rank " << r << ": " << got << " vs " << want);
  }
  return passes;
}

}  // namespace

// The report's medians and quantiles (method_statistics.cpp) rest on these: exact, whatever the
// values, in bounded memory.
BOOST_AUTO_TEST_CASE(order_statistics_are_exact_for_any_values) {
  std::mt19937_64 random(13);
  std::vector<double> mixed = {0.0,   -0.0, 5e-324, -5e-324, INFINITY, -INFINITY, NAN,     1e-300,
                               1e300, -1.0, 1.0,    1.0,     2.0,      0.5,       DBL_MAX, DBL_MIN};
  std::uniform_real_distribution<double> exponent(-300, 300);
  for (int i = 0; i < 5000; ++i) {
    mixed.push_back((random() % 2 ? 1 : -1) * std::pow(10.0, exponent(random)));
  }
  std::vector<std::uint64_t> every;
  for (std::uint64_t r = 0; r + 1 < mixed.size(); ++r) every.push_back(r);  // all but NaN's
  passes_and_check(mixed, every);
}

BOOST_AUTO_TEST_CASE(order_statistics_narrow_past_the_collect_limit_and_collect_up_to_it) {
  // One class of the top 16 bits holding exactly the limit: kept and sorted, one pass.
  const std::size_t limit = detail::OrderStatistics::collect_limit;
  std::vector<double> at(limit);
  for (std::size_t i = 0; i < limit; ++i) at[i] = 1.0 + static_cast<double>(i) * 1e-9;
  BOOST_TEST(passes_and_check(at, {0, limit / 2, limit - 1}) == 1);
  // One more value in that class: narrowed to the next 16 bits first (classes of about 1,000),
  // then kept.
  at.push_back(1.0 + 0.5e-9);
  BOOST_TEST(passes_and_check(at, {0, limit / 2, limit}) == 2);
  // 200,000 equal values: no class is ever small, so it narrows down to all 64 bits.
  const std::vector<double> same(200000, 3e-6);
  BOOST_TEST(passes_and_check(same, {0, 99999, 100000, 199999}) == 3);
}

BOOST_AUTO_TEST_CASE(a_claim_fires_at_2x_its_tolerance_and_not_at_half) {
  for (const double factor : {2.0, 0.5}) {
    ResultRow row = exact_row(example, "closed_form");
    row.result.claimed_s_max = row.result.s_max * (1 + factor * check_tol::claim_rel);
    const auto flags = flags_of({exact_row(example, reference_method()), row});
    BOOST_TEST(flagged(flags, "closed_form", "claim") == (factor > 1), factor);
  }
}

BOOST_AUTO_TEST_CASE(the_printed_formula_is_flagged_with_the_erratum_that_bites) {
  std::optional<Problem> bitten;
  for (const int n : {3, 4, 5, 6, 8}) {
    for (const double phi : {0.1, 1.0, 5.0, 50.0, 1000.0}) {
      const Problem p{n, phi, 1.0, 1.0};
      for (const auto& e : check_errata(p)) {
        if (e.bites && !bitten) bitten = p;
      }
    }
  }
  BOOST_TEST_REQUIRE(bitten.has_value());
  ResultRow printed{case_id(*bitten), *bitten,
                    run_method(*find_method("paper_printed"), *bitten, {})};
  ResultRow ref{case_id(*bitten), *bitten, reference_of(*bitten)};
  BOOST_TEST(flagged(flags_of({ref, printed}), "paper_printed", "erratum"));
}

// A figure over no data is none: a method without an ok result has no worst error (not 0).
BOOST_AUTO_TEST_CASE(a_method_without_ok_results_has_no_worst_error) {
  ResultRow failed = exact_row(example, "ipopt");
  failed.result.status = Status::failed;
  const auto cmp = compare(
      {exact_row(example, reference_method()), failed, exact_row(example, "nlopt_slsqp")}, {}, {});
  BOOST_TEST(cmp.methods.at("ipopt").ok == 0);
  BOOST_TEST(std::isnan(cmp.methods.at("ipopt").worst_error));
  BOOST_TEST(std::isnan(cmp.methods.at("ipopt").median_error));
  BOOST_TEST(cmp.methods.at("nlopt_slsqp").worst_error == 0.0);  // exact: a real 0
}

// Stale means "could have matched and did not": at the boundary, an entry whose method ran
// and whose where just holds a case of the run is stale; one whose where ends just before the
// run's cases, or whose method did not run, is not.
BOOST_AUTO_TEST_CASE(an_entry_is_stale_only_if_its_method_ran_inside_its_where) {
  auto entry = [](const std::string& id, const std::string& method, double n_low, double n_high) {
    KnownFinding k;
    k.id = id, k.reason = "test", k.kind = "status", k.method = method;
    k.where.n = std::make_pair(n_low, n_high);
    return k;
  };
  const std::vector<KnownFinding> registry{
      entry("ran-inside", "ipopt", 4, 4), entry("ran-outside", "ipopt", 4.5, 9),
      entry("ran-below", "ipopt", 1, 3.5), entry("did-not-run", "nlopt_mma", 4, 4),
      entry("any-method", "", 4, 4)};
  const auto cmp =
      compare({exact_row(example, reference_method()), exact_row(example, "ipopt")}, {}, registry);
  std::map<std::string, bool> stale;
  for (const auto& k : cmp.registry) stale[k.id] = k.stale;
  BOOST_TEST(stale.at("ran-inside"));
  BOOST_TEST(stale.at("any-method"));
  BOOST_TEST(!stale.at("ran-outside"));
  BOOST_TEST(!stale.at("ran-below"));
  BOOST_TEST(!stale.at("did-not-run"));
  // Matched, it is not stale.
  ResultRow failed = exact_row(example, "ipopt");
  failed.result.status = Status::failed;
  const auto matched = compare({exact_row(example, reference_method()), failed}, {}, registry);
  BOOST_TEST(!matched.registry.at(0).stale);
  BOOST_TEST(matched.registry.at(0).matched == 1);
}

// A result that says ok with a non-finite lambda1, lambda2 or s_max is never ok: the status
// check flags it, and a reference like that is no reference (its case's reference check fires).
BOOST_AUTO_TEST_CASE(an_ok_result_with_a_non_finite_number_is_flagged_never_ok) {
  const std::string& ref = reference_method();
  using Field = double MethodResult::*;
  const std::pair<Field, const char*> fields[] = {{&MethodResult::lambda1, "lambda1"},
                                                  {&MethodResult::lambda2, "lambda2"},
                                                  {&MethodResult::s_max, "s_max"}};
  for (const auto& [field, name] : fields) {
    for (const double bad : {INFINITY, -INFINITY, NAN}) {
      BOOST_TEST_CONTEXT(name << " = " << bad) {
        for (const char* method : {"closed_form", "ipopt"}) {
          ResultRow row = exact_row(example, method);
          row.result.*field = bad;
          const auto flags = flags_of({exact_row(example, ref), row});
          BOOST_TEST(flagged(flags, method, "status"));
          for (const auto& f : flags) {
            if (f.kind == CheckKind::status) {
              BOOST_TEST(f.detail.find(std::string("ok with a non-finite ") + name) == 0u,
                         f.detail);
            }
          }
        }
        ResultRow reference = exact_row(example, ref);
        reference.result.*field = bad;
        BOOST_TEST(
            flagged(flags_of({reference, exact_row(example, "closed_form")}), ref, "reference"));
      }
    }
  }
  // A bound answers with s_max alone (its lambda1 and lambda2 are NaN by design).
  ResultRow limit{case_id(example), example,
                  run_method(*find_method("physical_limit"), example, {})};
  BOOST_TEST_REQUIRE(std::isnan(limit.result.lambda2));
  BOOST_TEST(!flagged(flags_of({exact_row(example, ref), limit}), "physical_limit", "status"));
  limit.result.s_max = INFINITY;
  BOOST_TEST(flagged(flags_of({exact_row(example, ref), limit}), "physical_limit", "status"));
}

// At large n the judged numbers' own rounding is n-fold (docs/design.md §5): the end-velocity and
// feasibility checks charge check_tol::judged_rounding_ulps on the terms, so a correct result
// earns no flag there, and a planted error past the tolerance beyond that rounding fires (2x)
// while one inside it does not (0.5x). Hand-derived at rest with theta2 = kappa/(n-1) (kappa = 1:
// the end deceleration binds): v(t_f)'s terms n|theta1| + (n-1)|theta2| = 2(n-1) theta2 against
// s_max = c theta2/n give 2n(n-1) u; at tau = 1, Q = 0 and P's terms (n-1)(2n-3) theta2 against
// kappa give (2n-3) u, and the ratio itself u more: (2n-2) u, with u = judged_rounding_ulps eps.
BOOST_AUTO_TEST_CASE(at_large_n_rounding_earns_no_flag_and_moves_the_boundary_by_itself_alone) {
  const Problem p{4649, 1.0, 1.0, 1.0};
  const double u = check_tol::judged_rounding_ulps * DBL_EPSILON;
  const double n = p.n;
  const double velocity_rounding = 2.0 * n * (n - 1.0) * u;
  const double accel_rounding = (2.0 * n - 2.0) * u;
  const ResultRow closed{case_id(p), p, run_method(*find_method("closed_form"), p, {})};
  BOOST_TEST(flags_of({exact_row(p, reference_method()), closed}).empty());
  const double feasibility = effective_tolerance("closed_form", {}).feasibility;
  for (const double factor : {2.0, 0.5}) {
    BOOST_TEST_CONTEXT("at " << factor << " x the tolerance beyond the rounding") {
      ResultRow moving = exact_row(p, "closed_form");
      moving.result.end_velocity =
          (velocity_rounding + factor * check_tol::end_velocity_rel) * moving.result.s_max / p.tf;
      BOOST_TEST(flagged(flags_of({exact_row(p, reference_method()), moving}), "closed_form",
                         "end_velocity") == (factor > 1));
      ResultRow over = exact_row(p, "closed_form");
      over.result.max_accel_ratio = 1.0 + accel_rounding + factor * feasibility;
      over.result.max_accel_at = p.tf;
      BOOST_TEST(flagged(flags_of({exact_row(p, reference_method()), over}), "closed_form",
                         "infeasible") == (factor > 1));
    }
  }
}

// closed_form and certified earn no flag over the whole documented range: n 3..5000, kappa
// 1e-150..1e150 (invalid draws redrawn). Size and seed from the command line:
// test_compare -- --count 500 --seed 7 (docs/evidence.md runs the large family).
BOOST_AUTO_TEST_CASE(closed_form_and_certified_earn_no_flag_over_the_widest_box) {
  const long long count = test::family_count(6);
  std::mt19937_64 rng(test::family_seed());
  int redraws = 0;
  long long flags = 0;
  double worst_end_velocity = 0.0, worst_violation = -1.0;  // as computed, before the charge
  int largest_n = 0;
  for (long long i = 0; i < count; ++i) {
    const Problem p =
        test::random_problem(rng, 3, limits::n_max, limits::kappa_min, limits::kappa_max, &redraws);
    largest_n = std::max(largest_n, p.n);
    std::vector<ResultRow> rows;
    for (const char* method : {"certified", "closed_form"}) {
      rows.push_back({case_id(p), p, run_method(*find_method(method), p, {})});
    }
    const Comparison cmp = compare(rows, {}, {});
    for (const auto& row : cmp.rows) {
      worst_end_velocity = std::max(worst_end_velocity, row.errors.end_velocity_rel);
      worst_violation = std::max(worst_violation, row.errors.violation);
    }
    flags += static_cast<long long>(cmp.flags.size());
    BOOST_TEST_CONTEXT(test::describe(p)) {
      BOOST_TEST(cmp.flags.empty());
      for (const auto& f : cmp.flags) {
        BOOST_TEST_MESSAGE(f.method << " " << check_name(f.kind) << " " << f.size << " "
                                    << f.detail);
      }
    }
  }
  BOOST_TEST_MESSAGE("widest box: "
                     << count << " cases (" << redraws << " redraws), largest n " << largest_n
                     << ", " << flags << " flags; as computed: worst |v(t_f)| t_f / s_max "
                     << worst_end_velocity << ", worst violation " << worst_violation);
}

// The judgement of a few cases (case_judgement.hpp) against compare over several cases at once,
// with the methods' own results, faults planted in some and the shipped registry with a bounded
// entry added: the same flags, marks and errors row by row (require_same_judgement), and the
// planted faults among them, so the equality is not that of two empty lists.
BOOST_AUTO_TEST_CASE(the_judgement_of_a_few_cases_raises_compares_flags_row_by_row) {
  const std::vector<Problem> cases{example,
                                   {3, 1.0, 5000.0, 1.0},
                                   {5, 1.0, switch_kappa(5), 1.0},
                                   {8, 2.0, 0.125, 2.0},
                                   {6, 1.5, 3.0, 0.5}};
  std::vector<ResultRow> rows;
  for (const auto& p : cases) {
    for (const char* m : {"certified", "closed_form", "paper_printed", "nlopt_slsqp",
                          "general_poly_slsqp", "physical_limit"}) {
      rows.push_back({case_id(p), p, run_method(*find_method(m), p, {})});
    }
  }
  auto row = [&](std::size_t c, const char* method) -> MethodResult& {
    for (auto& r : rows) {
      if (r.case_id == case_id(cases[c]) && r.result.method == method) return r.result;
    }
    throw std::logic_error("no row");
  };
  row(0, "closed_form").s_max *= 1 + 1e-6;  // s_max_error, known by the bounded entry
  row(1, "closed_form").s_max *= 1 + 1e-6;  // the second: past its max_count, new
  row(2, "nlopt_slsqp").status = Status::failed;
  row(3, "certified").status = Status::failed;  // the case has no reference
  row(4, "closed_form").lambda1 = NAN;          // ok with a non-finite number
  row(1, "closed_form").claimed_s_max = row(1, "closed_form").s_max * (1 + 1e-9);
  auto& other = row(0, "closed_form");
  other.active_bound = other.active_bound == ActiveBound::velocity_peak
                           ? ActiveBound::end_deceleration
                           : ActiveBound::velocity_peak;
  auto registry = load_registry(ARCVERIFY_SOURCE_DIR "/reports/known_findings.toml");
  KnownFinding bounded;
  bounded.id = "planted-bounded";
  bounded.reason = "the test's";
  bounded.method = "closed_form";
  bounded.kind = "s_max_error";
  bounded.max_count = 1;
  registry.push_back(bounded);

  const Comparison cmp = compare(rows, {}, registry);
  const CaseJudgement judged = judge_rows(rows, {}, registry);
  require_same_judgement(rows, cmp, judged);
  std::set<std::string> kinds;
  long long over_bound = 0;
  for (const auto& f : judged.flags) {
    kinds.insert(std::string(check_name(f.kind)));
    over_bound += !f.over_bound.empty();
  }
  for (const char* kind :
       {"s_max_error", "status", "reference", "active_bound", "claim", "erratum"}) {
    BOOST_TEST(kinds.count(kind) == 1u, kind);
  }
  BOOST_TEST(over_bound == 1);
  BOOST_TEST(judged.known_flags > 0);
  BOOST_TEST(judged.new_flags > over_bound);
}

// Last (Boost.Test runs a file's cases in order): every kind of the table was raised by the
// comparison in some test above, so a kind added to the table needs a test that raises it.
BOOST_AUTO_TEST_CASE(every_check_of_the_table_was_raised_by_a_test_above) {
  for (const auto& c : check_table()) {
    BOOST_TEST(raised_kinds().count(std::string(c.name)) == 1u, c.name);
  }
}

// A share bound allows whole flags: 35 % of 10 results is 3.5, so at most 3 (rounded down,
// never up), and without a max_count floor the fourth is new.
BOOST_AUTO_TEST_CASE(a_share_bound_of_a_fractional_count_rounds_down) {
  BOOST_TEST(known_of(3, std::nullopt, 0.35, 10) == 3);
  BOOST_TEST(known_of(4, std::nullopt, 0.35, 10) == 3);
  BOOST_TEST(known_of(1, std::nullopt, 0.05, 10) == 0);  // half a flag allows none
}

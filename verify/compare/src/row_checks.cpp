#include "row_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string_view>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/accel_rounding.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify::detail {
namespace {

double rel(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// The printed formula is expected to differ: what it shows is which erratum bites.
void check_errata_row(RowUnderTest& t) {
  for (const auto& erratum : check_errata(t.row.problem)) {
    if (!erratum.bites) continue;
    const double size = erratum.id == "strict-inequality" ? erratum.printed - erratum.corrected
                                                          : rel(erratum.printed, erratum.corrected);
    t.flag(CheckKind::erratum, erratum.id, size, tol::closed_form_vs_certified);
  }
}

// What the rounding of a two-term result's numbers can account for (docs/design.md §5): its
// coefficients are doubles, each the rounded end of a few operations, scaled and evaluated again
// by the judge, and v(t_f) and P, Q are sums of terms up to n times their value, so
// check_tol::judged_rounding_ulps is charged on the terms' magnitudes. A check fires only past
// its tolerance beyond this; its size is that excess.
struct JudgedRounding {
  double end_velocity_rel = 0.0;  // on |v(t_f)| t_f / s_max(certified) [-]
  double violation = 0.0;         // on the certified max |a|/Phi [-]
};

JudgedRounding judged_rounding(const ResultRow& row, double reference_s_max) {
  const Problem& p = row.problem;
  const auto& r = row.result;
  const ScaledCoefficients k = scale(p, {r.lambda1, r.lambda2});
  const double u = check_tol::judged_rounding_ulps * std::numeric_limits<double>::epsilon();
  // v(t_f) = c (n theta1 + (n-1) theta2) / t_f (docs/design.md §1).
  const double terms = p.n * std::abs(k.theta1) + (p.n - 1.0) * std::abs(k.theta2);
  return {u * terms * p.c / std::abs(reference_s_max),
          accel_rounding_bound(p.n, kappa(p), k, r.max_accel_at / p.tf, r.max_accel_ratio,
                               check_tol::judged_rounding_ulps)};
}

void check_against_reference(RowUnderTest& t, const MethodResult& ref, const MethodTolerance& tol) {
  const auto& r = t.row.result;
  const auto& e = t.errors;
  if (!(e.s_max_rel <= tol.s_max_rel))
    t.flag(CheckKind::s_max_error, "", e.s_max_rel, tol.s_max_rel);
  if (!(e.lambda1_rel <= tol.s_max_rel))
    t.flag(CheckKind::lambda1_error, "", e.lambda1_rel, tol.s_max_rel);
  if (!(e.lambda2_rel <= tol.s_max_rel))
    t.flag(CheckKind::lambda2_error, "", e.lambda2_rel, tol.s_max_rel);
  const JudgedRounding rounding = judged_rounding(t.row, ref.s_max);
  const double violation = e.violation - rounding.violation;
  if (!(violation <= tol.feasibility))
    t.flag(CheckKind::infeasible, "", violation, tol.feasibility);
  const double end_velocity = e.end_velocity_rel - rounding.end_velocity_rel;
  if (!(end_velocity <= check_tol::end_velocity_rel)) {
    t.flag(CheckKind::end_velocity, "", end_velocity, check_tol::end_velocity_rel);
  }
  // A candidate does not say which bound binds (unknown): nothing to compare.
  if (has_role(r.method, MethodRole::subject) && r.active_bound != ActiveBound::unknown &&
      r.active_bound != ActiveBound::both && ref.active_bound != ActiveBound::both &&
      r.active_bound != ref.active_bound) {
    t.flag(CheckKind::active_bound,
           fmt::format("{} {} vs {} {}", r.method, to_string(r.active_bound), ref.method,
                       to_string(ref.active_bound)),
           NAN, NAN);
  }
}

// An external candidate's claimed s_max against the one its own coefficients give.
void check_claim(RowUnderTest& t) {
  const auto& r = t.row.result;
  if (!r.claimed_s_max) return;
  const double d = rel(*r.claimed_s_max, r.s_max);
  if (!(d <= check_tol::claim_rel)) {
    t.flag(CheckKind::claim,
           fmt::format("claimed s_max {:.17g}, its coefficients give {:.17g}", *r.claimed_s_max,
                       r.s_max),
           d, check_tol::claim_rel);
  }
}

// A result whose proof failed (proved false): the detail is the proof's reason, the message after
// the runner's marker (interval_not_proved, bracket_not_proved: method_result.hpp).
void flag_unproved(RowUnderTest& t, std::string_view marker) {
  const auto& r = t.row.result;
  if (!r.proved || *r.proved) return;
  const auto why = r.message.find(marker);
  t.flag(CheckKind::unproved,
         why == std::string::npos ? r.message : r.message.substr(why + marker.size()), NAN, NAN);
}

// The fields of an ok result that are not finite, "" when none: such a result is never ok
// (a bound answers with s_max alone; its lambda1 and lambda2 are NaN by design).
std::string non_finite_fields(const MethodResult& r) {
  std::string out;
  const auto add = [&](const char* name, double value) {
    if (!std::isfinite(value)) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  if (!has_role(r.method, MethodRole::bound)) {
    add("lambda1", r.lambda1);
    add("lambda2", r.lambda2);
  }
  add("s_max", r.s_max);
  return out;
}

}  // namespace

void RowUnderTest::flag(CheckKind kind, const std::string& detail, double size, double tolerance) {
  flags.push_back({row.case_id, row.problem, row.result.method, kind, detail, size, tolerance, "",
                   "", "", index});
  ++errors.flags;
}

// Why a result is not ok: its status and message, or the fields an ok status leaves
// non-finite; "" when it is ok.
std::string not_ok_reason(const MethodResult& r) {
  if (r.status != Status::ok) return std::string(to_string(r.status)) + ": " + r.message;
  const std::string fields = non_finite_fields(r);
  return fields.empty() ? "" : "ok with a non-finite " + fields + ": " + r.message;
}

namespace {

// The reference's own flags: none for its case, or an interval resting on the rounding model.
// False when there is nothing more to judge.
bool check_reference_row(RowUnderTest& t, const MethodResult* ref) {
  const auto& r = t.row.result;
  if (!ref) {
    const std::string why = not_ok_reason(r);
    t.flag(CheckKind::reference, why.empty() ? "no result for its case" : why, NAN, NAN);
    return false;
  }
  flag_unproved(t, interval_not_proved);
  return true;
}

}  // namespace

void check_row(RowUnderTest& t, const MethodResult* ref, const ToleranceOverrides& overrides) {
  const auto& row = t.row;
  const auto& r = row.result;
  auto& e = t.errors;
  e.s_max_rel = e.lambda1_rel = e.lambda2_rel = e.end_velocity_rel = NAN;
  e.violation = r.max_accel_ratio - 1.0;
  const auto role = role_of(r.method);
  if (role == MethodRole::reference && !check_reference_row(t, ref)) return;
  if (ref) {
    e.s_max_rel = rel(r.s_max, ref->s_max);
    e.lambda1_rel = rel(r.lambda1, ref->lambda1);
    e.lambda2_rel = rel(r.lambda2, ref->lambda2);
    e.end_velocity_rel = std::abs(r.end_velocity) * row.problem.tf / std::abs(ref->s_max);
  }
  if (role == MethodRole::printed) {
    check_errata_row(t);
    return;
  }
  if (const std::string why = not_ok_reason(r); !why.empty()) {
    t.flag(CheckKind::status, why, NAN, NAN);
    return;
  }
  // Another problem than the reference's: the bound checks judge it (bound_checks.hpp); its own
  // point must still be feasible.
  if (role == MethodRole::bound) {
    e.s_max_rel = e.lambda1_rel = e.lambda2_rel = e.end_velocity_rel = NAN;
    const double feasibility = effective_tolerance(r.method, overrides).feasibility;
    if (!(e.violation <= feasibility)) t.flag(CheckKind::infeasible, "", e.violation, feasibility);
    flag_unproved(t, bracket_not_proved);
    return;
  }
  check_claim(t);
  // Without a reference for this case, the reference's own flag says so.
  if (ref) check_against_reference(t, *ref, effective_tolerance(r.method, overrides));
}

}  // namespace arcverify::detail

#include "arcverify/compare/checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/best_possible.hpp"
#include "arcverify/solver/tolerances.hpp"

namespace arcverify {
namespace {

namespace t = check_target;
using T = ToleranceName;

constexpr std::array<ToleranceSpec, tolerance_name_count> tolerances{{
    {T::s_max_rel, "s_max_rel", true, 0.0, "methods/method_tolerances.hpp",
     "|x - x(reference)| / |x(reference)| for s_max, lambda1, lambda2; a bracket's width"},
    {T::feasibility, "feasibility", true, 0.0, "methods/method_tolerances.hpp",
     "certified max |a|/phi - 1 may reach this"},
    {T::end_velocity_rel, "end_velocity_rel", false, check_tol::end_velocity_rel,
     "compare/check_tolerances.hpp", "|v(t_f)| t_f / s_max(certified)"},
    {T::consistency_exact, "consistency_exact", false, check_tol::consistency_exact,
     "compare/check_tolerances.hpp",
     "spread of lambda2 t_f^(n-1) over equal (n, kappa), exact methods"},
    {T::consistency_optimizer_factor, "consistency_optimizer_factor", false,
     check_tol::consistency_optimizer_factor, "compare/check_tolerances.hpp",
     "an optimizer's spread, as a multiple of its s_max_rel"},
    {T::bound_rounding, "bound_rounding", false, check_tol::bound_rounding,
     "compare/check_tolerances.hpp",
     "a certified lower end may pass a certified upper end by this"},
    {T::transcription_gap_factor, "transcription_gap_factor", false,
     check_tol::transcription_gap_factor, "compare/check_tolerances.hpp",
     "a transcription of N intervals may fall short of the limit by this / N"},
    {T::claim_rel, "claim_rel", false, check_tol::claim_rel, "compare/check_tolerances.hpp",
     "a candidate's claimed s_max against its own coefficients"},
    {T::closed_form_vs_certified, "closed_form_vs_certified", false, tol::closed_form_vs_certified,
     "solver/tolerances.hpp", "the closed form against the certified optimum"},
    {T::certified_interval_width, "certified_interval_width", false, tol::certified_interval_width,
     "solver/tolerances.hpp", "the certified reference interval's relative width"},
    {T::judged_rounding_ulps, "judged_rounding_ulps", false, check_tol::judged_rounding_ulps,
     "compare/check_tolerances.hpp",
     "unit roundoffs charged on the terms of a two-term result's v(t_f), P and Q"},
}};

constexpr std::array<CheckSpec, check_kind_count> checks{{
    {CheckKind::status,
     "status",
     t::reference | t::subject | t::optimizer | t::bound,
     {},
     "",
     "the method's own verdict is not ok (failed, crashed, missing, ...)"},
    {CheckKind::reference,
     "reference",
     t::reference,
     {},
     "",
     "the case has no ok reference: nothing else of it can be judged"},
    {CheckKind::unproved,
     "unproved",
     t::reference | t::bound,
     {},
     "",
     "the reference interval (or a general polynomial's bracket) rests on the rounding model, "
     "not on the ball-arithmetic proof"},
    {CheckKind::s_max_error,
     "s_max_error",
     t::subject | t::optimizer,
     {T::s_max_rel},
     "",
     "s_max differs from the reference's"},
    {CheckKind::lambda1_error,
     "lambda1_error",
     t::subject | t::optimizer,
     {T::s_max_rel},
     "",
     "lambda1 differs from the reference's"},
    {CheckKind::lambda2_error,
     "lambda2_error",
     t::subject | t::optimizer,
     {T::s_max_rel},
     "",
     "lambda2 differs from the reference's"},
    {CheckKind::infeasible,
     "infeasible",
     t::reference | t::subject | t::optimizer | t::bound,
     {T::feasibility, T::judged_rounding_ulps},
     "a two-term result's excess beyond the rounding judged_rounding_ulps charges on P and Q",
     "the certified maximum of |a|/phi over [0, t_f] exceeds 1"},
    {CheckKind::end_velocity,
     "end_velocity",
     t::reference | t::subject | t::optimizer,
     {T::end_velocity_rel, T::judged_rounding_ulps},
     "the excess beyond the rounding judged_rounding_ulps charges on v(t_f)",
     "the end condition v(t_f) = 0 fails"},
    {CheckKind::consistency,
     "consistency",
     t::reference | t::subject | t::optimizer,
     {T::consistency_exact, T::consistency_optimizer_factor},
     "consistency_exact for the reference and subject, consistency_optimizer_factor x s_max_rel "
     "for an optimizer",
     "cases of equal (n, kappa) disagree on lambda2 t_f^(n-1)"},
    {CheckKind::active_bound,
     "active_bound",
     t::subject,
     {},
     "",
     "the closed form's binding bound differs from the reference's"},
    {CheckKind::claim,
     "claim",
     t::candidate,
     {T::claim_rel},
     "",
     "a candidate's claimed s_max differs from the one its own coefficients give"},
    {CheckKind::erratum,
     "erratum",
     t::printed,
     {T::closed_form_vs_certified},
     "",
     "the printed formula differs from the corrected one: which erratum bites (expected)"},
    {CheckKind::below_two_term,
     "below_two_term",
     t::polynomial_bound,
     {T::bound_rounding, T::s_max_rel},
     "upper end: bound_rounding; lower end: s_max_rel",
     "a polynomial of degree >= n below the two-term optimum its family contains"},
    {CheckKind::above_limit,
     "above_limit",
     t::bound,
     {T::bound_rounding},
     "",
     "a certified feasible distance above the physical limit"},
    {CheckKind::brackets_apart,
     "brackets_apart",
     t::polynomial_bound,
     {T::bound_rounding},
     "",
     "two general solvers of the same degree whose brackets do not overlap"},
    {CheckKind::transcription_gap,
     "transcription_gap",
     t::transcription_bound,
     {T::transcription_gap_factor},
     "transcription_gap_factor / N intervals",
     "a transcription further below the limit than its discretization allows"},
}};

// The table is in the enum's order, so an entry is found by its kind's value; a kind added to
// the enum without its entry (or the reverse) fails here.
static_assert(checks.size() == check_kind_count);
static_assert(static_cast<std::size_t>(CheckKind::transcription_gap) + 1 == check_kind_count);
static_assert(static_cast<std::size_t>(T::judged_rounding_ulps) + 1 == tolerance_name_count);
constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < checks.size(); ++i) {
    if (static_cast<std::size_t>(checks[i].kind) != i) return false;
  }
  for (std::size_t i = 0; i < tolerances.size(); ++i) {
    if (static_cast<std::size_t>(tolerances[i].name) != i) return false;
  }
  return true;
}
static_assert(in_enum_order());

}  // namespace

std::span<const CheckSpec> check_table() {
  return checks;
}

std::span<const ToleranceSpec> tolerance_table() {
  return tolerances;
}

const CheckSpec& check_spec(CheckKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  if (i >= checks.size()) throw std::logic_error(fmt::format("no check of kind {}", i));
  return checks[i];
}

std::string_view check_name(CheckKind kind) {
  return check_spec(kind).name;
}

const ToleranceSpec& tolerance_spec(ToleranceName name) {
  return tolerances.at(static_cast<std::size_t>(name));
}

const CheckSpec* find_check(std::span<const CheckSpec> table, CheckKind kind) {
  const auto it =
      std::find_if(table.begin(), table.end(), [&](const CheckSpec& c) { return c.kind == kind; });
  return it == table.end() ? nullptr : &*it;
}

std::uint16_t targets_of(const std::string& method, bool claims) {
  const auto role = role_of(method);
  if (!role) return 0;
  std::uint16_t out = 0;
  switch (*role) {
    case MethodRole::reference:
      out = t::reference;
      break;
    case MethodRole::subject:
      out = t::subject;
      break;
    case MethodRole::printed:
      out = t::printed;
      break;
    case MethodRole::optimizer:
      out = t::optimizer;
      break;
    case MethodRole::bound: {
      const auto kind = bound_kind_of(method);
      out = kind == BoundKind::polynomial      ? t::polynomial_bound
            : kind == BoundKind::transcription ? t::transcription_bound
                                               : t::limit_bound;
      break;
    }
  }
  return claims ? out | t::candidate : out;
}

bool applies_to(const CheckSpec& check, const std::string& method, bool claims) {
  return (check.targets & targets_of(method, claims)) != 0;
}

std::string targets_text(std::uint16_t targets) {
  std::string out;
  auto add = [&](std::string_view what) {
    out += out.empty() ? "" : ", ";
    out += what;
  };
  struct Named {
    std::uint16_t bit;
    std::string_view name;
  };
  constexpr std::array<Named, 4> roles{{{t::reference, "reference"},
                                        {t::subject, "subject"},
                                        {t::printed, "printed"},
                                        {t::optimizer, "optimizer"}}};
  constexpr std::array<Named, 3> bounds{{{t::polynomial_bound, "bound (polynomial)"},
                                         {t::transcription_bound, "bound (transcription)"},
                                         {t::limit_bound, "bound (limit)"}}};
  for (const auto& [bit, name] : roles) {
    if (targets & bit) add(name);
  }
  if ((targets & t::bound) == t::bound) {
    add("bound");
  } else {
    for (const auto& [bit, name] : bounds) {
      if (targets & bit) add(name);
    }
  }
  if (targets & t::candidate) add("candidate (claims an s_max)");
  return out.empty() ? "none" : out;
}

std::string tolerance_text(const CheckSpec& check) {
  std::string out;
  for (const auto& name : check.tolerances) {
    if (!name) continue;
    const ToleranceSpec& spec = tolerance_spec(*name);
    out += out.empty() ? "" : "; ";
    out += spec.per_method ? fmt::format("{} = per method", spec.key)
                           : fmt::format("{} = {:g}", spec.key, spec.value);
  }
  if (out.empty()) return "none (a verdict)";
  if (!check.tolerance_note.empty()) out += fmt::format(" ({})", check.tolerance_note);
  return out;
}

Json tolerances_json(const ToleranceOverrides& overrides, std::span<const CheckSpec> table) {
  Json per_method = Json::object();
  for (const auto& m : all_methods()) {
    if (!m.tolerance) continue;
    const auto eff = effective_tolerance(m.name, overrides);
    per_method[m.name] = {{"s_max_rel", eff.s_max_rel}, {"feasibility", eff.feasibility}};
  }
  // The first keys as summary.json has always had them (the history store reads them).
  Json out = {{"methods", per_method},
              {"end_velocity_rel", check_tol::end_velocity_rel},
              {"consistency_exact", check_tol::consistency_exact},
              {"certified_interval_width", tol::certified_interval_width}};
  for (const auto& spec : tolerances) {
    if (!spec.per_method && !out.contains(spec.key)) out[std::string(spec.key)] = spec.value;
  }
  Json by_check = Json::object();
  for (const auto& check : table) {
    Json names = Json::array();
    for (const auto& name : check.tolerances) {
      if (name) names.push_back(tolerance_spec(*name).key);
    }
    by_check[std::string(check.name)] = names;
  }
  out["checks"] = by_check;
  return out;
}

std::string checks_markdown(std::span<const CheckSpec> table) {
  auto cell = [](std::string_view s) {
    std::string out;
    for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out =
      "| kind | applies to | tolerance (name = value) | meaning |\n|---|---|---|---|\n";
  for (const auto& check : table) {
    out += fmt::format("| `{}` | {} | {} | {} |\n", check.name, cell(targets_text(check.targets)),
                       cell(tolerance_text(check)), cell(check.meaning));
  }
  return out;
}

Json checks_json(std::span<const CheckSpec> table) {
  Json list = Json::array();
  for (const auto& check : table) {
    Json names = Json::array();
    for (const auto& name : check.tolerances) {
      if (name) names.push_back(tolerance_spec(*name).key);
    }
    list.push_back({{"kind", check.name},
                    {"applies_to", targets_text(check.targets)},
                    {"tolerances", names},
                    {"tolerance", tolerance_text(check)},
                    {"meaning", check.meaning}});
  }
  Json tols = Json::array();
  for (const auto& spec : tolerances) {
    tols.push_back({{"name", spec.key},
                    {"per_method", spec.per_method},
                    {"value", spec.per_method ? Json() : Json(spec.value)},
                    {"where", spec.where},
                    {"meaning", spec.meaning}});
  }
  return {{"checks", list}, {"tolerances", tols}};
}

}  // namespace arcverify

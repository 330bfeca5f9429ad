#include "arcverify/compare/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/accel_rounding.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "bound_checks.hpp"
#include "consistency.hpp"
#include "method_statistics.hpp"

namespace arcverify {
namespace {

double rel(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// One row under judgement: its flags go to the comparison's list, counted on the row.
struct RowUnderTest {
  const ResultRow& row;
  std::size_t index;
  RowErrors& errors;
  std::vector<Flag>& flags;

  void flag(CheckKind kind, const std::string& detail, double size, double tolerance) {
    flags.push_back({row.case_id, row.problem, row.result.method, kind, detail, size, tolerance, "",
                     "", "", index});
    ++errors.flags;
  }
};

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

// Why a result is not ok: its status and message, or the fields an ok status leaves
// non-finite; "" when it is ok.
std::string not_ok_reason(const MethodResult& r) {
  if (r.status != Status::ok) return std::string(to_string(r.status)) + ": " + r.message;
  const std::string fields = non_finite_fields(r);
  return fields.empty() ? "" : "ok with a non-finite " + fields + ": " + r.message;
}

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

// Where the comparison raises each check of the table: a kind added to the table without its
// place here fails the build (-Wswitch under -Werror: no default).
enum class RaisedIn : std::uint8_t { row, consistency_groups, bound_checks };
constexpr RaisedIn raised_in(CheckKind kind) {
  switch (kind) {
    case CheckKind::status:
    case CheckKind::reference:
    case CheckKind::unproved:
    case CheckKind::s_max_error:
    case CheckKind::lambda1_error:
    case CheckKind::lambda2_error:
    case CheckKind::infeasible:
    case CheckKind::end_velocity:
    case CheckKind::active_bound:
    case CheckKind::claim:
    case CheckKind::erratum:
      return RaisedIn::row;  // check_row
    case CheckKind::consistency:
      return RaisedIn::consistency_groups;  // consistency.hpp
    case CheckKind::below_two_term:
    case CheckKind::above_limit:
    case CheckKind::brackets_apart:
    case CheckKind::transcription_gap:
      return RaisedIn::bound_checks;  // bound_checks.hpp
  }
  throw std::logic_error("a check kind outside the table");
}
constexpr bool every_kind_raised() {
  for (std::size_t i = 0; i < check_kind_count; ++i) {
    if (raised_in(static_cast<CheckKind>(i)) > RaisedIn::bound_checks) return false;
  }
  return true;
}
static_assert(every_kind_raised());

// The methods in the catalogue's order, whatever order the results arrived in.
std::vector<std::string> catalogue_order(std::vector<std::string> methods) {
  const auto known_order = method_names();
  auto rank = [&](const std::string& m) {
    const auto it = std::find(known_order.begin(), known_order.end(), m);
    return static_cast<std::size_t>(it - known_order.begin());
  };
  std::stable_sort(methods.begin(), methods.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return methods;
}

}  // namespace

namespace detail {

// compare(): the passes after the intake, with its private parts.
struct Judgement {
  ResultIntake& intake;
  const ToleranceOverrides& overrides;
  Comparison out;

  // The case's reference as the checks see it, or none where it is missing or not ok.
  std::optional<MethodResult> reference_of(std::uint32_t case_index) const {
    const auto& ref = intake.references_[case_index];
    if (!ref || !ref->ok) return std::nullopt;
    MethodResult r;
    r.method = intake.methods_[ref->method];
    r.status = Status::ok;
    r.s_max = ref->s_max, r.lambda1 = ref->lambda1, r.lambda2 = ref->lambda2;
    r.active_bound = ref->active_bound;
    return r;
  }

  std::uint32_t case_of(const std::string& case_id) const { return intake.case_index_.at(case_id); }

  std::uint32_t method_of(const std::string& method) const {
    const auto& m = intake.methods_;
    return static_cast<std::uint32_t>(std::find(m.begin(), m.end(), method) - m.begin());
  }

  // Each row against its case's reference; its errors go into its record, in place.
  void judge_rows(MethodStatistics& statistics, ConsistencyGroups& consistency) {
    RowsOnDisk& stored = *intake.on_disk_;
    stored.flush();
    RowsOnDisk::Reader reader(stored);
    ComparedRow row;
    std::uint32_t c = 0;
    std::optional<MethodResult> ref;
    for (std::size_t i = 0; reader.next(row); ++i) {
      if (i == 0 || row.case_id != *intake.case_ids_[c]) {
        c = case_of(row.case_id);
        ref = reference_of(c);
      }
      row.errors = {};
      RowUnderTest t{row, i, row.errors, out.flags};
      check_row(t, ref ? &*ref : nullptr, overrides);
      statistics.add(row.result, row.errors);
      consistency.add(row, i, method_of(row.result.method), c);
      stored.rewrite_errors(reader.record_end(), row.errors);
    }
    out.rows.on_disk_ = std::move(intake.on_disk_);
  }

  void judge_groups(ConsistencyGroups& consistency) {
    for (auto& f :
         consistency.flags(overrides, intake.methods_, intake.case_ids_, intake.problems_)) {
      out.flags.push_back(std::move(f));
    }
    const auto reference = [&](const std::string& id) { return reference_of(case_of(id)); };
    for (const auto& b : check_bounds(intake.bound_rows_, reference, overrides)) {
      out.flags.push_back({b.of->case_id, b.of->problem, b.of->result.method, b.kind, b.detail,
                           b.size, b.tolerance, "", "", "", b.row});
    }
  }

  void run(std::vector<KnownFinding> registry) {
    out.registry = std::move(registry);
    out.method_order = catalogue_order(intake.methods_);
    MethodStatistics statistics;
    ConsistencyGroups consistency(intake.problems_);
    judge_rows(statistics, consistency);
    while (!statistics.done()) {  // the medians' further passes (order_statistics.hpp)
      for (const auto& row : out.rows) statistics.see(row.result, row.errors);
      statistics.end_pass();
    }
    judge_groups(consistency);
    statistics.summarize(out.methods, overrides);
    mark_and_count();
    out.cases = std::move(intake.problems_);
  }

  void mark_and_count() {
    std::map<std::string, long long> results;
    for (const auto& [method, s] : out.methods) results[method] = s.results;
    out.known_flags = mark_known(out.flags, out.registry, results);
    mark_stale(out.registry, results, intake.problems_);
    out.new_flags = static_cast<long long>(out.flags.size()) - out.known_flags;
    for (const auto& f : out.flags) {
      auto& s = out.methods[f.method];
      ++(f.known() ? s.known_flags : s.new_flags);
      auto& counts = out.rows.flag_counts_[f.row];
      ++counts.first;
      counts.second += !f.known();
    }
  }
};

}  // namespace detail

ComparedRows::iterator::iterator(const ComparedRows& rows)
    : rows_(&rows), reader_(std::make_shared<RowsOnDisk::Reader>(*rows.on_disk_)) {
  index_ = static_cast<std::size_t>(-1);
  ++*this;
}

ComparedRows::iterator& ComparedRows::iterator::operator++() {
  if (!reader_->next(row_)) {
    reader_.reset();
    return *this;
  }
  ++index_;
  const auto it = rows_->flag_counts_.find(index_);
  row_.errors.flags = it == rows_->flag_counts_.end() ? 0 : it->second.first;
  row_.errors.new_flags = it == rows_->flag_counts_.end() ? 0 : it->second.second;
  return *this;
}

ResultIntake::ResultIntake() : on_disk_(std::make_shared<RowsOnDisk>()) {}

std::uint32_t ResultIntake::method_index(const std::string& method) {
  const auto it = std::find(methods_.begin(), methods_.end(), method);
  if (it != methods_.end()) return static_cast<std::uint32_t>(it - methods_.begin());
  methods_.push_back(method);
  return static_cast<std::uint32_t>(methods_.size() - 1);
}

bool ResultIntake::add(const ResultRow& row) {
  const auto [at, fresh_case] =
      case_index_.emplace(row.case_id, static_cast<std::uint32_t>(case_index_.size()));
  const std::uint32_t c = at->second;
  const std::uint32_t m = method_index(row.result.method);
  if (fresh_case) {
    case_ids_.push_back(&at->first);
    problems_.push_back(row.problem);
    method_bits_.push_back(0);
    references_.emplace_back();
  }
  bool fresh = true;
  if (m < 64) {
    fresh = (method_bits_[c] >> m & 1U) == 0;
    method_bits_[c] |= std::uint64_t{1} << m;
  } else {
    fresh = more_methods_.emplace(c, m).second;
  }
  const auto role = role_of(row.result.method);
  const auto& r = row.result;
  if (role == MethodRole::reference) {
    references_[c] =
        Reference{r.s_max, r.lambda1, r.lambda2, r.active_bound, not_ok_reason(r).empty(), m};
  }
  if (role == MethodRole::bound) bound_rows_.emplace_back(on_disk_->size(), row);
  on_disk_->append(row);
  return fresh;
}

bool ResultIntake::has(const std::string& case_id, const std::string& method) const {
  const auto c = case_index_.find(case_id);
  const auto m = std::find(methods_.begin(), methods_.end(), method);
  if (c == case_index_.end() || m == methods_.end()) return false;
  const auto index = static_cast<std::uint32_t>(m - methods_.begin());
  return index < 64 ? (method_bits_[c->second] >> index & 1U) != 0
                    : more_methods_.count({c->second, index}) != 0;
}

std::size_t ResultIntake::size() const {
  return on_disk_ ? on_disk_->size() : 0;
}

Comparison compare(ResultIntake intake, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry) {
  detail::Judgement j{intake, overrides, {}};
  j.run(std::move(registry));
  return std::move(j.out);
}

Comparison compare(const std::vector<ResultRow>& rows, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry) {
  ResultIntake intake;
  for (const auto& row : rows) intake.add(row);
  return compare(std::move(intake), overrides, std::move(registry));
}

}  // namespace arcverify

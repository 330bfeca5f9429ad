#include "bound_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <variant>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/methods/best_possible.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify::detail {
namespace {

using IndexedRow = std::pair<std::size_t, ResultRow>;

struct CaseRows {
  std::optional<MethodResult> two_term;  // the reference
  const IndexedRow* limit = nullptr;
  std::vector<const IndexedRow*> general;         // polynomial brackets
  std::vector<const IndexedRow*> transcriptions;  // certified lower bounds of the limit
};

long long degree_of(const ResultRow& row) {
  return polynomial_degree(row.result, row.problem);
}

bool usable(const MethodResult* r) {
  return r && r->status == Status::ok && std::isfinite(r->s_max);
}

long long intervals_of(const MethodResult& r) {
  for (const auto& [key, value] : r.options) {
    if (key == "intervals" && std::holds_alternative<long long>(value)) {
      return std::get<long long>(value);
    }
  }
  return 0;
}

// A transcription is a trajectory: at or below the limit, and within its discretization gap.
void check_transcription(const IndexedRow& row, const ResultRow& limit_row,
                         std::vector<BoundBreach>& out) {
  const std::size_t i = row.first;
  const double lower = row.second.result.s_max, limit = limit_row.result.s_max;
  if (!std::isfinite(lower)) return;
  if (!(lower <= limit * (1 + check_tol::bound_rounding))) {
    out.push_back({i, &row.second, CheckKind::above_limit,
                   fmt::format("{:.12g} m > limit {:.12g} m", lower, limit),
                   (lower - limit) / limit, check_tol::bound_rounding});
    return;
  }
  const long long intervals = intervals_of(row.second.result);
  if (intervals <= 0) return;
  const double gap = (limit - lower) / limit;
  const double allowed = check_tol::transcription_gap_factor / static_cast<double>(intervals);
  if (!(gap <= allowed)) {
    out.push_back({i, &row.second, CheckKind::transcription_gap,
                   fmt::format("{:.12g} m below the limit {:.12g} m with {} intervals", lower,
                               limit, intervals),
                   gap, allowed});
  }
}

// A general polynomial of degree m >= n against the two-term optimum its family contains.
void check_against_two_term(const IndexedRow& g, const MethodResult& two_term, double tolerance,
                            std::vector<BoundBreach>& out) {
  const auto [lower, upper] = *g.second.result.s_bracket;
  const double two_term_s_max = two_term.s_max;
  if (!(upper >= two_term_s_max * (1 - check_tol::bound_rounding))) {
    out.push_back({g.first, &g.second, CheckKind::below_two_term,
                   fmt::format("upper end {:.12g} m < two-term {:.12g} m", upper, two_term_s_max),
                   (two_term_s_max - upper) / two_term_s_max, check_tol::bound_rounding});
  } else if (!(lower >= two_term_s_max * (1 - tolerance))) {
    out.push_back({g.first, &g.second, CheckKind::below_two_term,
                   fmt::format("lower end {:.12g} m < two-term {:.12g} m", lower, two_term_s_max),
                   (two_term_s_max - lower) / two_term_s_max, tolerance});
  }
}

void check_general(const CaseRows& c, const IndexedRow& g, const ToleranceOverrides& overrides,
                   std::vector<BoundBreach>& out) {
  const auto [lower, upper] = *g.second.result.s_bracket;
  const double tolerance = effective_tolerance(g.second.result.method, overrides).s_max_rel;
  if (usable(c.two_term ? &*c.two_term : nullptr) && degree_of(g.second) >= g.second.problem.n) {
    check_against_two_term(g, *c.two_term, tolerance, out);
  }
  if (c.limit && usable(&c.limit->second.result) &&
      !(lower <= c.limit->second.result.s_max * (1 + check_tol::bound_rounding))) {
    const double limit = c.limit->second.result.s_max;
    out.push_back({g.first, &g.second, CheckKind::above_limit,
                   fmt::format("lower end {:.12g} m > limit {:.12g} m", lower, limit),
                   (lower - limit) / limit, check_tol::bound_rounding});
  }
  for (const IndexedRow* other : c.general) {
    if (other->first <= g.first || degree_of(other->second) != degree_of(g.second)) continue;
    const auto [other_lower, other_upper] = *other->second.result.s_bracket;
    const double gap = std::max(lower - other_upper, other_lower - upper);
    if (gap > check_tol::bound_rounding * lower) {
      out.push_back({other->first, &other->second, CheckKind::brackets_apart,
                     fmt::format("[{:.12g}, {:.12g}] m vs {} [{:.12g}, {:.12g}] m", other_lower,
                                 other_upper, g.second.result.method, lower, upper),
                     gap / lower, check_tol::bound_rounding});
    }
  }
}

void check_case(const CaseRows& c, const ToleranceOverrides& overrides,
                std::vector<BoundBreach>& out) {
  for (const IndexedRow* g : c.general) check_general(c, *g, overrides, out);
  const bool limit_usable = c.limit && usable(&c.limit->second.result);
  if (limit_usable) {
    for (const IndexedRow* t : c.transcriptions) check_transcription(*t, c.limit->second, out);
  }
  if (usable(c.two_term ? &*c.two_term : nullptr) && limit_usable &&
      !(c.two_term->s_max <= c.limit->second.result.s_max * (1 + check_tol::bound_rounding))) {
    const double two_term_s_max = c.two_term->s_max, limit = c.limit->second.result.s_max;
    out.push_back({c.limit->first, &c.limit->second, CheckKind::above_limit,
                   fmt::format("two-term {:.12g} m > limit {:.12g} m", two_term_s_max, limit),
                   (two_term_s_max - limit) / limit, check_tol::bound_rounding});
  }
}

}  // namespace

std::vector<BoundBreach> check_bounds(const std::vector<IndexedRow>& rows,
                                      const ReferenceLookup& reference,
                                      const ToleranceOverrides& overrides) {
  std::map<std::string, CaseRows> cases;
  for (const auto& indexed : rows) {
    const auto& row = indexed.second;
    if (row.result.status != Status::ok) continue;
    auto& slot = cases[row.case_id];
    const auto kind = bound_kind_of(row.result.method);
    if (kind == BoundKind::limit) slot.limit = &indexed;
    if (kind == BoundKind::polynomial && row.result.s_bracket) slot.general.push_back(&indexed);
    if (kind == BoundKind::transcription) slot.transcriptions.push_back(&indexed);
  }
  std::vector<BoundBreach> out;
  for (auto& [id, c] : cases) {
    c.two_term = reference(id);
    check_case(c, overrides, out);
  }
  return out;
}

}  // namespace arcverify::detail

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

struct CaseRows {
  const ResultRow* two_term = nullptr;  // the reference
  const ResultRow* limit = nullptr;
  std::vector<std::size_t> general;         // polynomial brackets
  std::vector<std::size_t> transcriptions;  // certified lower bounds of the limit
};

long long degree_of(const ResultRow& row) {
  return polynomial_degree(row.result, row.problem);
}

bool usable(const ResultRow* row) {
  return row && row->result.status == Status::ok && std::isfinite(row->result.s_max);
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
void check_transcription(const Comparison& c, std::size_t i, const ResultRow& limit_row,
                         std::vector<BoundBreach>& out) {
  const double lower = c.rows[i].result.s_max, limit = limit_row.result.s_max;
  if (!std::isfinite(lower)) return;
  if (!(lower <= limit * (1 + check_tol::bound_rounding))) {
    out.push_back({i, "above_limit", fmt::format("{:.12g} m > limit {:.12g} m", lower, limit),
                   (lower - limit) / limit, check_tol::bound_rounding});
    return;
  }
  const long long intervals = intervals_of(c.rows[i].result);
  if (intervals <= 0) return;
  const double gap = (limit - lower) / limit;
  const double allowed = check_tol::transcription_gap_factor / static_cast<double>(intervals);
  if (!(gap <= allowed)) {
    out.push_back({i, "transcription_gap",
                   fmt::format("{:.12g} m below the limit {:.12g} m with {} intervals", lower,
                               limit, intervals),
                   gap, allowed});
  }
}

}  // namespace

std::vector<BoundBreach> check_bounds(const Comparison& c, const ToleranceOverrides& overrides) {
  std::map<std::string, CaseRows> cases;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const auto& row = c.rows[i];
    const auto role = role_of(row.result.method);
    auto& slot = cases[row.case_id];
    if (role == MethodRole::reference) slot.two_term = &row;
    if (role != MethodRole::bound || row.result.status != Status::ok) continue;
    const auto kind = bound_kind_of(row.result.method);
    if (kind == BoundKind::limit) slot.limit = &row;
    if (kind == BoundKind::polynomial && row.result.s_bracket) slot.general.push_back(i);
    if (kind == BoundKind::transcription) slot.transcriptions.push_back(i);
  }
  std::vector<BoundBreach> out;
  for (const auto& [id, rows] : cases) {
    for (std::size_t i : rows.general) {
      const auto& g = c.rows[i];
      const auto [lower, upper] = *g.result.s_bracket;
      const double tolerance = effective_tolerance(g.result.method, overrides).s_max_rel;
      if (usable(rows.two_term) && degree_of(g) >= g.problem.n) {
        const double two = rows.two_term->result.s_max;
        if (!(upper >= two * (1 - check_tol::bound_rounding))) {
          out.push_back({i, "below_two_term",
                         fmt::format("upper end {:.12g} m < two-term {:.12g} m", upper, two),
                         (two - upper) / two, check_tol::bound_rounding});
        } else if (!(lower >= two * (1 - tolerance))) {
          out.push_back({i, "below_two_term",
                         fmt::format("lower end {:.12g} m < two-term {:.12g} m", lower, two),
                         (two - lower) / two, tolerance});
        }
      }
      if (usable(rows.limit) &&
          !(lower <= rows.limit->result.s_max * (1 + check_tol::bound_rounding))) {
        const double limit = rows.limit->result.s_max;
        out.push_back({i, "above_limit",
                       fmt::format("lower end {:.12g} m > limit {:.12g} m", lower, limit),
                       (lower - limit) / limit, check_tol::bound_rounding});
      }
      for (std::size_t j : rows.general) {
        if (j <= i || degree_of(c.rows[j]) != degree_of(g)) continue;
        const auto [other_lower, other_upper] = *c.rows[j].result.s_bracket;
        const double gap = std::max(lower - other_upper, other_lower - upper);
        if (gap > check_tol::bound_rounding * lower) {
          out.push_back({j, "brackets_apart",
                         fmt::format("[{:.12g}, {:.12g}] m vs {} [{:.12g}, {:.12g}] m", other_lower,
                                     other_upper, g.result.method, lower, upper),
                         gap / lower, check_tol::bound_rounding});
        }
      }
    }
    if (usable(rows.limit)) {
      for (std::size_t i : rows.transcriptions) check_transcription(c, i, *rows.limit, out);
    }
    if (usable(rows.two_term) && usable(rows.limit) &&
        !(rows.two_term->result.s_max <=
          rows.limit->result.s_max * (1 + check_tol::bound_rounding))) {
      const double two = rows.two_term->result.s_max, limit = rows.limit->result.s_max;
      out.push_back({static_cast<std::size_t>(rows.limit - c.rows.data()), "above_limit",
                     fmt::format("two-term {:.12g} m > limit {:.12g} m", two, limit),
                     (two - limit) / limit, check_tol::bound_rounding});
    }
  }
  return out;
}

}  // namespace arcverify::detail

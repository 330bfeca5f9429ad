#pragma once
// Internal: the checks of the table that judge one row against its case's reference
// (docs/design.md §5: status, reference, unproved, the s_max, lambda1 and lambda2 errors,
// infeasible, end_velocity, active_bound, claim, erratum). The run's comparison (comparison.cpp)
// and the judgement of a few cases (case_judgement.cpp) both raise them here, so that the two
// cannot judge a row differently.
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::detail {

// One row under judgement: its flags go to `flags`, counted on the row's errors.
struct RowUnderTest {
  const ResultRow& row;
  std::size_t index;  // its place among the rows judged together (Flag::row)
  RowErrors& errors;
  std::vector<Flag>& flags;

  void flag(CheckKind kind, const std::string& detail, double size, double tolerance);
};

// Why a result is not ok: its status and message, or the fields an ok status leaves
// non-finite; "" when it is ok. A reference that is not ok is none for its case.
std::string not_ok_reason(const MethodResult& r);

// Every row check on t.row: its errors against `ref` (the case's reference, nullptr when the
// case has none that is ok) written into t.errors, its flags raised.
void check_row(RowUnderTest& t, const MethodResult* ref, const ToleranceOverrides& overrides);

}  // namespace arcverify::detail

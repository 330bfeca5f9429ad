#pragma once
// Internal: the checks of the best-possible methods (docs/design.md §5), which solve wider problems
// than the reference and so are judged against each other, per case:
//   below_two_term   general polynomial of degree m >= n: its upper end below the two-term
//                    optimum (the family contains it), or its lower end below it by more
//                    than the method's tolerance (the solver missed the optimum);
//   above_limit      a certified feasible distance (general lower end, or the two-term
//                    optimum) above the physical limit;
//   brackets_apart   two general solvers of the same degree whose brackets do not overlap;
//   transcription_gap  a transcription of N intervals further below the limit than
//                    check_tol::transcription_gap_factor / N (relative).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::detail {

struct BoundBreach {
  std::size_t row;      // its place in Comparison::rows
  const ResultRow* of;  // the row itself
  CheckKind kind;
  std::string detail;
  double size, tolerance;
};

// The case's reference result, if it has one that is ok.
using ReferenceLookup = std::function<std::optional<MethodResult>(const std::string& case_id)>;

// `rows`: the best-possible methods' rows with their places.
std::vector<BoundBreach> check_bounds(const std::vector<std::pair<std::size_t, ResultRow>>& rows,
                                      const ReferenceLookup& reference,
                                      const ToleranceOverrides& overrides);

}  // namespace arcverify::detail

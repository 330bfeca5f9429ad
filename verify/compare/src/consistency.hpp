#pragma once
// Internal: the consistency check (docs/design.md §5). Cases of equal (n, kappa) are the same
// normalized problem, so each method's normalized answer theta2 = lambda2 tf^(n-1) must agree over
// them. The groups are found among the cases first (4 B a case), so that only the rows of a case
// that shares its (n, kappa) keep an entry (24 B), sorted once: most large grids have none.
#include <cstdint>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::detail {

class ConsistencyGroups {
 public:
  // The intake's cases, by case index.
  explicit ConsistencyGroups(const std::vector<Problem>& cases);
  // Rows of ok status, not printed formulas and not best-possible methods, take part. `method`
  // and `case_index` are the intake's indices.
  void add(const ResultRow& row, std::size_t index, std::uint32_t method, std::uint32_t case_index);
  // For each group of two or more whose spread passes its tolerance, a flag on the member
  // furthest from the median. `method_names` and `case_ids` resolve the indices.
  std::vector<Flag> flags(const ToleranceOverrides& overrides,
                          const std::vector<std::string>& method_names,
                          const std::vector<const std::string*>& case_ids,
                          const std::vector<Problem>& cases);

 private:
  static constexpr std::uint32_t alone = UINT32_MAX;
  struct Entry {
    double theta;
    std::uint32_t row, case_index, group;
    std::uint32_t method;
  };
  std::vector<std::uint32_t> group_of_;  // per case: its (n, kappa) group in their order, or alone
  std::vector<Entry> entries_;
};

}  // namespace arcverify::detail

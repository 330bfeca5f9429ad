#pragma once
// Internal: the consistency check (DESIGN §4). Cases of equal (n, kappa) are the same normalized
// problem, so each method's normalized answer theta2 = lambda2 tf^(n-1) must agree over them.
// A compact entry per judged row (32 B), sorted once: no map of groups, whose count can reach
// the number of rows.
#include <cstdint>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::detail {

class ConsistencyGroups {
 public:
  // Rows of ok status, not printed formulas and not best-possible methods, take part. `method`
  // and `case_index` are the intake's indices.
  void add(const ResultRow& row, std::size_t index, std::uint32_t method, std::uint32_t case_index);
  // For each group of two or more whose spread passes its tolerance, a flag on the member
  // furthest from the median. `method_names` and `cases` resolve the indices.
  std::vector<Flag> flags(const ToleranceOverrides& overrides,
                          const std::vector<std::string>& method_names,
                          const std::vector<const std::string*>& case_ids,
                          const std::vector<Problem>& problems);

 private:
  struct Entry {
    double kappa_key;  // kappa to 11 significant digits: equal up to the rounding of phi tf^2 / c
    double theta;
    std::uint32_t row, case_index;
    std::uint16_t method;
    std::int16_t n;
  };
  std::vector<Entry> entries_;
};

}  // namespace arcverify::detail

#pragma once
// Internal: the per-method summary of a comparison, accumulated one row at a time. The medians
// and time quantiles are exact, so each row keeps two doubles (16 B) until the summary is made.
#include <map>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::detail {

class MethodStatistics {
 public:
  void add(const MethodResult& r, const RowErrors& e);
  // The counts, worst and median errors and times; not the flag counts.
  void summarize(std::map<std::string, MethodSummary>& methods,
                 const ToleranceOverrides& overrides);

 private:
  struct Samples {
    MethodSummary summary;
    std::vector<double> errors, times;
  };
  std::map<std::string, Samples> by_method_;
};

}  // namespace arcverify::detail

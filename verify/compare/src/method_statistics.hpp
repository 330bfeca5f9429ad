#pragma once
// Internal: the per-method summary of a comparison, accumulated one row at a time. Its medians
// and time quantiles are exact, by order statistics over passes of the rows
// (order_statistics.hpp), so no value is kept a result.
#include <map>
#include <string>

#include "arcverify/compare/comparison.hpp"
#include "order_statistics.hpp"

namespace arcverify::detail {

class MethodStatistics {
 public:
  // The first pass: every row once.
  void add(const MethodResult& r, const RowErrors& e);
  // Then, until done(): every row again, and end_pass().
  bool done();
  void see(const MethodResult& r, const RowErrors& e);
  void end_pass();
  // The counts, worst and median errors and times; not the flag counts.
  void summarize(std::map<std::string, MethodSummary>& methods,
                 const ToleranceOverrides& overrides);

 private:
  struct Samples {
    MethodSummary summary;
    OrderStatistics errors, times;  // s_max errors of ok results; every wall time
  };
  void want_ranks();
  std::map<std::string, Samples> by_method_;
  bool ranks_wanted_ = false;
};

}  // namespace arcverify::detail

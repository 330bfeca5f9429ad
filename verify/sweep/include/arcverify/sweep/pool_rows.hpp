#pragma once
// The sweep's worker pool (docs/design.md §4.2) kept open for a caller that judges small batches
// as they come (the hunt, §4.10), the rows kept in memory instead of streamed to a run
// directory. Its workers are forked once, on the first batch, and each batch's message carries
// its tasks' cases, so that a batch costs its tasks and a message per worker, not a fork per
// worker, and a candidate's session in a worker stays open from batch to batch. The same
// workers, the same crash and timeout policy as a sweep's: a method that crashes or hangs costs
// its task alone, and its worker is replaced.
#include <memory>
#include <string>
#include <vector>

#include "arcverify/results/result_line.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

namespace detail {
class WorkerPool;
struct Task;
}  // namespace detail

class RowPool {
 public:
  // `settings`: the methods (in the order of each case's rows), their options, case_timeout_s
  // and candidates; its cases are not used.
  RowPool(const Grid& settings, int jobs);
  ~RowPool();  // ends the workers
  RowPool(const RowPool&) = delete;
  RowPool& operator=(const RowPool&) = delete;

  // Every (case, method) of `methods` (each one of the settings'); rows case by case, each
  // case's methods in the order given. Throws std::invalid_argument for a method the settings
  // do not have, std::runtime_error for an internal failure (a worker's line that does not
  // parse).
  std::vector<ResultRow> run(const std::vector<GridCase>& cases,
                             const std::vector<std::string>& methods);

 private:
  Grid grid_;  // the settings, with the cases of the batch being run
  int jobs_;
  std::vector<detail::Task> tasks_;
  std::vector<ResultRow> rows_;
  std::unique_ptr<detail::WorkerPool> pool_;  // started by the first run
};

}  // namespace arcverify

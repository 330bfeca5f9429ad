#pragma once
// Internal to reproduce: a results file's lines in the order of a shard's pairs
// (pair_positions.hpp), whatever order they were written in (the sweep writes them as its
// workers finish; a resume appends), sorted on disk in bounded memory: the lines are read once
// and cut into runs of at most `run_bytes` of text, each sorted and written to a file of
// `temp_dir`, then merged, at most limits::reproduce_merge_fan_in runs at a time. Memory holds
// one run while cutting and one line a run while merging, never one entry a result.
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "pair_positions.hpp"

namespace arcverify::bundle {
namespace limits {
// Text of the lines held at once while a results file is cut into sorted runs.
inline constexpr std::size_t reproduce_sort_run_bytes = std::size_t{4} << 20;
// Runs merged at once (each an open file).
inline constexpr std::size_t reproduce_merge_fan_in = 128;
}  // namespace limits

namespace detail {

struct SortedRun;  // a run on disk (ordered_results.cpp)

struct OrderedLine {
  std::uint64_t position = not_here;
  std::string text;
};

class OrderedResults {
 public:
  // Reads PATH by the one JSONL policy (a torn last line counts as absent, any other defect is
  // InvalidInput naming the file and the line); lines of pairs outside `positions` are passed
  // over. `temp_dir` must exist and be private to this reader.
  OrderedResults(const std::string& path, const PairPositions& positions,
                 const std::string& temp_dir,
                 std::size_t run_bytes = limits::reproduce_sort_run_bytes);
  ~OrderedResults();
  OrderedResults(const OrderedResults&) = delete;
  OrderedResults& operator=(const OrderedResults&) = delete;

  // The next line in position order; false after the last. A pair given twice is InvalidInput
  // naming the file, the case and the method.
  bool next(OrderedLine& line);

 private:
  void cut_runs(std::size_t run_bytes);
  std::string write_run(std::vector<OrderedLine>& lines);
  void merge_down();

  std::string path_, temp_dir_;
  const PairPositions& positions_;
  std::vector<std::string> run_paths_;
  std::vector<std::unique_ptr<SortedRun>> open_;
  std::size_t runs_made_ = 0;  // run files named so far (cut and merged)
  std::uint64_t last_ = not_here;
};

}  // namespace detail
}  // namespace arcverify::bundle

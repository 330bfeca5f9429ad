#pragma once
// Internal to reproduce: the (case, method) pairs of a recorded grid's shard, in case order, and
// where each pair's line lies in a results file, so that two files written in any order are
// read side by side in case order without holding their rows.
#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/shard.hpp"

namespace arcverify::bundle::detail {

inline constexpr std::uint64_t no_line = ~std::uint64_t{0};

class ResultIndex {
 public:
  // Every case of `grid` in `shard`, each with every method of the grid.
  ResultIndex(const Grid& grid, const Shard& shard);

  std::size_t size() const { return cases_.size() * methods_; }
  // Pair t: the index of its case in the grid and of its method in grid.methods.
  std::size_t case_of(std::size_t t) const { return cases_[t / methods_]; }
  std::size_t method_of(std::size_t t) const { return t % methods_; }

  // For each pair, the offset of its line in PATH, or no_line. Lines of other pairs are passed
  // over (another shard's, a method not here); a pair given twice is InvalidInput naming the file
  // and the line, as is anything scan_jsonl refuses. A torn last line counts as absent.
  std::vector<std::uint64_t> locate(const std::string& path) const;

 private:
  std::vector<std::uint32_t> cases_;
  std::size_t methods_ = 0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys_;  // (key of the pair, pair), sorted
};

// The line that starts at an offset of a file.
class LineReader {
 public:
  // Throws InvalidInput naming the file when it cannot be read.
  explicit LineReader(const std::string& path);
  std::string at(std::uint64_t offset);

 private:
  std::string path_;
  std::ifstream in_;
};

}  // namespace arcverify::bundle::detail

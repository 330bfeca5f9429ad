#pragma once
// Internal to reproduce: where each (case, method) of a recorded grid's shard stands in the
// shard's case order, found from a result line's case id and method. Holds one entry a case of
// the grid (its id's hash and index), never one a result.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/shard.hpp"

namespace arcverify::bundle::detail {

inline constexpr std::uint64_t not_here = ~std::uint64_t{0};

class PairPositions {
 public:
  // `grid` must outlive this.
  PairPositions(const Grid& grid, const Shard& shard);

  // The pairs of the shard: its cases, each with every method of the grid, in that order.
  std::uint64_t size() const { return cases_in_shard_ * methods_; }
  // Pair t: the index of its case in the grid and of its method in grid.methods.
  std::size_t case_of(std::uint64_t t) const {
    return static_cast<std::size_t>(t / methods_) * static_cast<std::size_t>(shard_.n) +
           static_cast<std::size_t>(shard_.k - 1);
  }
  std::size_t method_of(std::uint64_t t) const { return static_cast<std::size_t>(t % methods_); }
  // "case ID method M", for a message about pair t.
  std::string name(std::uint64_t t) const {
    return "case " + grid_.cases[case_of(t)].id() + " method " + grid_.methods[method_of(t)];
  }

  // The position of the pair a result line names, or not_here for a pair outside the shard
  // (another shard's case, a method or a case not in the grid).
  std::uint64_t position(const std::string& case_id, const std::string& method) const;

 private:
  const Grid& grid_;
  Shard shard_;
  std::uint64_t methods_ = 0, cases_in_shard_ = 0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> ids_;  // (hash of a case id, its index)
};

}  // namespace arcverify::bundle::detail

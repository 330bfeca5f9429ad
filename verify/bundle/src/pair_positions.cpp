#include "pair_positions.hpp"

#include <algorithm>

namespace arcverify::bundle::detail {
namespace {

// FNV-1a, 64 bits. Cases whose ids collide are told apart by their ids (position()).
std::uint64_t id_hash(const std::string& case_id) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : case_id) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace

PairPositions::PairPositions(const Grid& grid, const Shard& shard)
    : grid_(grid), shard_(shard), methods_(grid.methods.size()) {
  const std::size_t first = static_cast<std::size_t>(shard.k - 1);
  const std::size_t cases = grid.cases.size();
  cases_in_shard_ = cases > first ? (cases - first - 1) / static_cast<std::size_t>(shard.n) + 1 : 0;
  ids_.reserve(cases);
  for (std::size_t i = 0; i < cases; ++i) {
    ids_.emplace_back(id_hash(grid.cases[i].id()), static_cast<std::uint32_t>(i));
  }
  std::sort(ids_.begin(), ids_.end());
}

std::uint64_t PairPositions::position(const std::string& case_id, const std::string& method) const {
  const auto m = std::find(grid_.methods.begin(), grid_.methods.end(), method);
  if (m == grid_.methods.end()) return not_here;
  const std::uint64_t h = id_hash(case_id);
  for (auto it = std::lower_bound(ids_.begin(), ids_.end(), std::make_pair(h, std::uint32_t{0}));
       it != ids_.end() && it->first == h; ++it) {
    if (grid_.cases[it->second].id() != case_id) continue;
    if (!in_shard(it->second, shard_)) return not_here;
    return static_cast<std::uint64_t>(it->second / static_cast<std::size_t>(shard_.n)) * methods_ +
           static_cast<std::uint64_t>(m - grid_.methods.begin());
  }
  return not_here;
}

}  // namespace arcverify::bundle::detail

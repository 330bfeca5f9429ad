#pragma once
// A deterministic slice of a grid, so that the grid runs as a job array (docs/design.md §4.4).
#include <cstddef>
#include <string>

#include "arcverify/results/manifest.hpp"  // limits::shards_max, which a manifest is checked by

namespace arcverify {

struct Shard {
  int k = 1;  // this slice, 1-based
  int n = 1;  // slices in all
};
// Parses "K/N" (1 <= K <= N <= limits::shards_max); throws InvalidInput naming the text.
Shard parse_shard(const std::string& text);
// Case i (0-based, in expansion order) belongs to slice (i mod N) + 1.
bool in_shard(std::size_t case_index, const Shard& shard);

}  // namespace arcverify

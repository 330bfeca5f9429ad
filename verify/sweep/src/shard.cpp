#include "arcverify/sweep/shard.hpp"

#include <sstream>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.k >> slash >> s.n) || slash != '/' || !in.eof() || s.n < 1 || s.k < 1 ||
      s.k > s.n || s.n > limits::shards_max) {
    throw InvalidInput("--shard must be K/N with 1 <= K <= N <= " +
                       std::to_string(limits::shards_max) + ", got '" + text + "'");
  }
  return s;
}

bool in_shard(std::size_t case_index, const Shard& shard) {
  return static_cast<int>(case_index % static_cast<std::size_t>(shard.n)) + 1 == shard.k;
}

}  // namespace arcverify

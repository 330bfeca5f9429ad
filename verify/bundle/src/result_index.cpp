#include "result_index.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "arcverify/results/jsonl.hpp"

namespace arcverify::bundle::detail {
namespace {

// FNV-1a over "case id \x1f method": 64 bits, so that a collision among a run's pairs is as
// unlikely as a torn disk; a line found under a colliding key is caught when it is read (its case
// id and method are checked against the pair's).
std::uint64_t pair_key(const std::string& case_id, const std::string& method) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](unsigned char c) { h = (h ^ c) * 1099511628211ULL; };
  for (unsigned char c : case_id) mix(c);
  mix(0x1f);
  for (unsigned char c : method) mix(c);
  return h;
}

}  // namespace

ResultIndex::ResultIndex(const Grid& grid, const Shard& shard) : methods_(grid.methods.size()) {
  for (std::size_t i = 0; i < grid.cases.size(); ++i) {
    if (in_shard(i, shard)) cases_.push_back(static_cast<std::uint32_t>(i));
  }
  keys_.reserve(size());
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    const std::string id = grid.cases[cases_[c]].id();
    for (std::size_t m = 0; m < methods_; ++m) {
      keys_.emplace_back(pair_key(id, grid.methods[m]),
                         static_cast<std::uint32_t>(c * methods_ + m));
    }
  }
  std::sort(keys_.begin(), keys_.end());
}

std::vector<std::uint64_t> ResultIndex::locate(const std::string& path) const {
  std::vector<std::uint64_t> offsets(size(), no_line);
  std::uint64_t offset = 0;
  scan_jsonl(path, [&](const std::string& text, const Json& j, long long) {
    const std::uint64_t start = offset;
    offset += text.size() + 1;
    const std::uint64_t key =
        pair_key(j.at("case_id").get<std::string>(), j.at("method").get<std::string>());
    auto it = std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(key, std::uint32_t{0}));
    if (it == keys_.end() || it->first != key) return;
    if (offsets[it->second] != no_line) {
      throw InvalidInput(fmt::format("a second result for case {} method {}",
                                     j.at("case_id").get<std::string>(),
                                     j.at("method").get<std::string>()));
    }
    offsets[it->second] = start;
  });
  return offsets;
}

LineReader::LineReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw InvalidInput(path + ": cannot be read");
}

std::string LineReader::at(std::uint64_t offset) {
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  std::string line;
  if (!std::getline(in_, line))
    throw InvalidInput(fmt::format("{}: no line at byte {}", path_, offset));
  return line;
}

}  // namespace arcverify::bundle::detail

#include "order_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace arcverify::detail {
namespace {

constexpr std::uint64_t sign_bit = std::uint64_t{1} << 63;
constexpr std::size_t digits = 1 << 16;

// Unsigned order equals the doubles' order (-0 just below +0).
std::uint64_t key_of(double value) {
  std::uint64_t u = 0;
  std::memcpy(&u, &value, sizeof u);
  return (u & sign_bit) != 0 ? ~u : u | sign_bit;
}

double value_of(std::uint64_t key) {
  const std::uint64_t u = (key & sign_bit) != 0 ? key & ~sign_bit : ~key;
  double value = 0.0;
  std::memcpy(&value, &u, sizeof value);
  return value;
}

}  // namespace

void OrderStatistics::count(double value) {
  if (std::isnan(value)) return;
  if (first_.empty()) first_.assign(digits, 0);
  ++size_;
  nonpositive_ += value <= 0.0;
  ++first_[key_of(value) >> 48];
}

void OrderStatistics::want(std::uint64_t rank) {
  if (rank >= size_) throw std::logic_error("OrderStatistics: a rank past the values");
  Target t;
  t.rank = rank;
  narrow(t, first_);
  targets_.push_back(t);
}

// The class of the next 16 bits that holds the target's rank.
void OrderStatistics::narrow(Target& t, const Histogram& histogram) {
  std::uint64_t below = t.below;
  std::size_t d = 0;
  while (below + histogram[d] <= t.rank) below += histogram[d++];
  t.below = below;
  t.prefix = t.prefix << 16 | d;
  t.bits += 16;
  t.in_class = histogram[d];
  t.found = t.bits == 64;
  if (t.found) t.key = t.prefix;
  t.collect = !t.found && t.in_class <= collect_limit;
}

bool OrderStatistics::done() const {
  return std::all_of(targets_.begin(), targets_.end(), [](const Target& t) { return t.found; });
}

void OrderStatistics::see(double value) {
  if (std::isnan(value)) return;
  if (!pass_open_) open_pass();
  const std::uint64_t key = key_of(value);
  for (auto& [c, histogram] : histograms_) {
    if (key >> (64 - c.first) == c.second) ++histogram[key >> (48 - c.first) & (digits - 1)];
  }
  for (auto& [c, keys] : kept_) {
    if (key >> (64 - c.first) == c.second) keys.push_back(key);
  }
}

// Each class still open gets a histogram, or (if small) a list of its keys: once per class,
// however many targets share it.
void OrderStatistics::open_pass() {
  first_ = {};
  for (const auto& t : targets_) {
    if (t.found) continue;
    const ClassKey c{t.bits, t.prefix};
    if (t.collect) {
      kept_[c].reserve(t.in_class);
    } else {
      histograms_.try_emplace(c, digits, 0);
    }
  }
  pass_open_ = true;
}

void OrderStatistics::end_pass() {
  if (!pass_open_) open_pass();  // a pass over no values
  for (auto& [c, keys] : kept_) std::sort(keys.begin(), keys.end());
  for (auto& t : targets_) {
    if (t.found) continue;
    const ClassKey c{t.bits, t.prefix};
    if (t.collect) {
      const auto& keys = kept_.at(c);
      if (keys.size() != t.in_class) {
        throw std::logic_error("OrderStatistics: the values changed between passes");
      }
      t.key = keys[t.rank - t.below];
      t.found = true;
    } else {
      narrow(t, histograms_.at(c));
    }
  }
  histograms_.clear();
  kept_.clear();
  pass_open_ = false;
}

double OrderStatistics::value(std::uint64_t rank) const {
  for (const auto& t : targets_) {
    if (t.rank == rank && t.found) return value_of(t.key);
  }
  throw std::logic_error("OrderStatistics: a rank not wanted, or not yet found");
}

}  // namespace arcverify::detail

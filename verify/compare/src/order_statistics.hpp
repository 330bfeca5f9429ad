#pragma once
// Internal: exact order statistics (the k-th smallest) of a stream of doubles that can be read
// again, in memory that does not grow with the stream: radix selection on the values'
// order-preserving bit patterns. The first pass counts every value by its top 16 bits; each
// later pass narrows every wanted rank to the next 16 bits among the values of its class, or,
// once its class holds at most `collect_limit` values, keeps those and sorts them. At most four
// passes after the first, usually one. A summary's medians and quantiles over 3,000,000 results
// then cost two 256 KiB histograms a method, not 16 B a result (docs/performance.md, the report).
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace arcverify::detail {

class OrderStatistics {
 public:
  static constexpr std::size_t collect_limit = 1 << 16;

  // The first pass: every value once (NaN is left out).
  void count(double value);
  std::uint64_t size() const { return size_; }
  std::uint64_t nonpositive() const { return nonpositive_; }  // values <= 0

  // After the first pass: a rank wanted, 0-based, below size().
  void want(std::uint64_t rank);
  // True when every wanted rank is known; otherwise every value must be seen again (any order,
  // the same values), and the pass ended.
  bool done() const;
  void see(double value);
  void end_pass();
  // The value at a wanted rank, once done().
  double value(std::uint64_t rank) const;

 private:
  using Histogram = std::vector<std::uint32_t>;  // 65536 counts
  struct Target {
    std::uint64_t rank = 0;      // among all values
    std::uint64_t prefix = 0;    // the known top `bits` of its key
    int bits = 0;                // 0, 16, 32, 48 or 64 (found)
    std::uint64_t below = 0;     // values whose key is below the class of `prefix`
    std::uint64_t in_class = 0;  // values in that class
    bool collect = false;        // this pass keeps the class's keys
    bool found = false;
    std::uint64_t key = 0;  // once found
  };
  using ClassKey = std::pair<int, std::uint64_t>;  // (bits, prefix)

  void narrow(Target& t, const Histogram& histogram);
  void open_pass();

  std::uint64_t size_ = 0, nonpositive_ = 0;
  Histogram first_;  // the first pass's, kept until the ranks are placed
  std::vector<Target> targets_;
  std::map<ClassKey, Histogram> histograms_;             // this pass's, per class narrowed
  std::map<ClassKey, std::vector<std::uint64_t>> kept_;  // this pass's, per class collected
  bool pass_open_ = false;
};

}  // namespace arcverify::detail

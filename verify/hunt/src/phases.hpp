#pragma once
// Internal to the hunt: the cases of its first two phases (docs/design.md §4.10), and the seeded
// generator they draw from (splitmix64: the same sequence on every platform, unlike the
// standard library's distributions).
#include <cstdint>
#include <vector>

#include "arcverify/hunt/hunt_box.hpp"

namespace arcverify::detail {

class HuntRandom {
 public:
  explicit HuntRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  // in [0, 1)
  std::size_t below(std::size_t n);

 private:
  std::uint64_t state_;
};

// The box's 16 corners; then every n (or, past 64 values, 64 of them log-spaced, both ends
// included) at kappa's ends, at its regime switch and 1e-6 beside it on both sides (where they
// lie in the box), t_f and c at their corners in turn; the ends of n first, so that a cut keeps
// the extremes. Each case once, at most `cap`.
std::vector<HuntCase> corner_cases(const HuntBox& box, std::size_t cap);

// A Latin-hypercube sample of `count` points over (n, kappa, t_f, c): each axis cut into
// `count` strata, one point in each, the strata paired by seeded permutations; n log-weighted.
std::vector<HuntCase> fill_cases(const HuntBox& box, std::size_t count, HuntRandom& random);

// One uniform point of the box (a restart with no start left).
HuntCase random_case(const HuntBox& box, HuntRandom& random);

// Values near v in [lo, hi] with few significant digits, simplest first: 1, 2, 5 x 10^k, then
// one digit, two, three; within a level nearest first; none with as many digits as v has.
std::vector<std::vector<double>> simpler_values(double v, double lo, double hi);
int significant_digits(double v);

}  // namespace arcverify::detail

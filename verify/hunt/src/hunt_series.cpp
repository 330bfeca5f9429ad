#include "arcverify/hunt/hunt_series.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "arcverify/results/result_fields.hpp"

namespace arcverify {
namespace {

// The grid's own hash function (verify/sweep's grid.cpp): FNV-1a, 64 bits.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

HuntSeries hunt_series(const Grid& grid, const HuntOptions& options) {
  const HuntBox b = box_of(grid);
  const Json key = {{"box",
                     {{"n", {b.n_lo, b.n_hi}},
                      {"kappa", {b.kappa_lo, b.kappa_hi}},
                      {"tf", {b.tf_lo, b.tf_hi}},
                      {"c", {b.c_lo, b.c_hi}}}},
                    {"methods", options.methods},
                    {"evaluations", options.evaluations},
                    {"budget_s", options.budget_s},
                    {"grid_hash", grid.hash}};
  return {"hunt:" + grid.source, fmt::format("hunt-{:016x}", fnv1a(key.dump()))};
}

}  // namespace arcverify

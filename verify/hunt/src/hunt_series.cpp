#include "arcverify/hunt/hunt_series.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "arcverify/results/result_fields.hpp"

namespace arcverify {
namespace {

// FNV-1a's offset basis, where the series' hashes start (a grid's start from its own, §4.1).
constexpr std::uint64_t fnv1a_basis = 14695981039346656037ULL;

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
  return {"hunt:" + grid.source, fmt::format("hunt-{:016x}", fnv1a(fnv1a_basis, key.dump()))};
}

}  // namespace arcverify

#pragma once
// Internal to grid files: one axis (a list, linspace, logspace, range) and the error every grid
// key reports, naming the file, the line and the key.
#include <toml++/toml.h>
#include <string>
#include <vector>

namespace arcverify::detail {

// An axis holds at most this many values, a grid at most this many cases: a grid's cases are
// held in memory for the whole sweep (24 bytes each), and a bigger one is a typo or a job for
// several grids.
inline constexpr long long axis_values_max = 1000000;
inline constexpr long long grid_cases_max = 10000000;

[[noreturn]] void grid_error(const std::string& source, const toml::node& node,
                             const std::string& key, const std::string& what);

// The values of one axis; integer_axis (n) allows `range` and checks each value is a degree.
std::vector<double> axis_values(const std::string& source, const toml::node& node,
                                const std::string& key, bool integer_axis);

}  // namespace arcverify::detail

#pragma once
// Internal to grid files: one axis (a list, linspace, logspace, range) and the error every grid
// key reports, naming the file, the line and the key.
#include <toml++/toml.h>
#include <string>
#include <vector>

namespace arcverify::detail {

[[noreturn]] void grid_error(const std::string& source, const toml::node& node,
                             const std::string& key, const std::string& what);

// The values of one axis; integer_axis (n) allows `range` and checks each value is a degree.
std::vector<double> axis_values(const std::string& source, const toml::node& node,
                                const std::string& key, bool integer_axis);

}  // namespace arcverify::detail

#pragma once
// Method options: every option a method takes is a row of its option table (option_table.hpp),
// may be overridden as "method.key=value" (command line, grid files), and is echoed in every
// result.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/results/method_result.hpp"

namespace arcverify {

struct MethodSpec;

// Overrides per method name.
using OptionOverrides = std::map<std::string, Options>;

// Parses "method.key=value": the one parser of an option's text. Throws InvalidInput for an
// unknown method or key, a value that does not parse as the row's type, or one outside the row's
// allowed range or values (check_options).
void add_override(OptionOverrides& overrides, std::string_view assignment);

// The defaults of `spec`'s table with `overrides` applied (the table's key order).
Options merged_options(const MethodSpec& spec, const OptionOverrides& overrides);

// Typed access to a complete option set. A missing key or another type is a defect of the
// method's own code (its defaults name every key it reads): std::logic_error.
double option_double(const Options& options, std::string_view key);
long long option_int(const Options& options, std::string_view key);
std::string option_string(const Options& options, std::string_view key);

}  // namespace arcverify

#pragma once
// Method options: every option a method takes has a default in the catalogue, may be overridden
// as "method.key=value" (command line, grid files), and is echoed in every result.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/results/method_result.hpp"

namespace arcverify {

struct MethodSpec;

// Overrides per method name.
using OptionOverrides = std::map<std::string, Options>;

// Parses "method.key=value". Throws InvalidInput for an unknown method or key, a value that
// does not parse as the default's type, or one the method's check refuses (MethodSpec::check).
void add_override(OptionOverrides& overrides, std::string_view assignment);

// The defaults of `spec` with `overrides` applied (key order of the defaults).
Options merged_options(const MethodSpec& spec, const OptionOverrides& overrides);

// Typed access to a complete option set. A missing key or another type is a defect of the
// method's own code (its defaults name every key it reads): std::logic_error.
double option_double(const Options& options, std::string_view key);
long long option_int(const Options& options, std::string_view key);
std::string option_string(const Options& options, std::string_view key);

// The allowed values of one option, for a method's check: each throws InvalidInput naming the
// key, the value and what is allowed. Bounds are inclusive; an integer option is compared as a
// number.
void require_between(const Options& options, std::string_view key, double lo, double hi);
void require_one_of(const Options& options, std::string_view key,
                    const std::vector<std::string>& allowed);
// Every integer option a method converts to int: within [lo, INT_MAX].
void require_int_at_least(const Options& options, std::string_view key, long long lo);

}  // namespace arcverify

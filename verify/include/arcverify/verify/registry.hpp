#pragma once
// Every method arcverify runs, by name, with its options and their defaults.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

struct MethodSpec {
  std::string name;         // as on the command line and in every report
  std::string description;  // one line
  Options defaults;         // every option the method takes, with its default
  // Runs the method with a complete option set (defaults merged with overrides). Never throws
  // for a valid problem: failures are statuses.
  std::function<MethodResult(const Problem&, const Options&)> run;
};

// In report order: closed forms, reference, optimizers.
const std::vector<MethodSpec>& all_methods();
const MethodSpec* find_method(std::string_view name);
std::vector<std::string> method_names();

// Parses "all" or a comma-separated list; throws InvalidInput naming an unknown method.
std::vector<std::string> parse_method_list(std::string_view list);

// Overrides per method: "method.key=value". Throws InvalidInput for an unknown method or key
// or a value that does not parse as the default's type.
using OptionOverrides = std::map<std::string, Options>;
void add_override(OptionOverrides& overrides, std::string_view assignment);

// The defaults of `spec` with `overrides` applied (key order of the defaults).
Options merged_options(const MethodSpec& spec, const OptionOverrides& overrides);

// Typed access; throws InvalidInput if a key is missing or of another type.
double option_double(const Options& options, std::string_view key);
long long option_int(const Options& options, std::string_view key);
std::string option_string(const Options& options, std::string_view key);

// Runs one method with the given overrides; times it; never throws for a valid problem.
MethodResult run_method(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides);

}  // namespace arcverify

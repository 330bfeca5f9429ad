#pragma once
// The method options a manifest records (`overrides`: only what --option or a grid's [options]
// changed; `options`: every method's effective set), read back typed: a JSON integer is an
// integer option, a JSON float a number, a string a string, so that a resume or a report sets
// them again without a round-trip through "method.key=value" text (docs/design.md §4.3, §4.4).
#include <map>
#include <string>

#include "arcverify/results/manifest.hpp"
#include "arcverify/results/method_result.hpp"

namespace arcverify {

// Method -> its options, in the recorded order. Throws InvalidInput naming `where` and the key
// (manifest.overrides.METHOD.KEY) for a value that is not an integer, a number or a string.
std::map<std::string, Options> recorded_overrides(const Manifest& manifest,
                                                  const std::string& where);
std::map<std::string, Options> recorded_options(const Manifest& manifest, const std::string& where);

}  // namespace arcverify

#pragma once
// An option override given as a typed value (a grid file's TOML value, a manifest's recorded
// JSON), without a round-trip through "method.key=value" text: the same checks as add_override's.
#include <string_view>

#include "arcverify/methods/method_options.hpp"

namespace arcverify {

// Sets method.key to `value`: an integer is taken for a number option (as text "1" is); any other
// type than the row's is refused. Throws InvalidInput as add_override does (unknown method or
// key, another type, a value outside the row's allowed range or values).
void add_override(OptionOverrides& overrides, std::string_view method, std::string_view key,
                  const OptionValue& value);

}  // namespace arcverify

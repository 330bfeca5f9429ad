#pragma once
// Which valid cases a method can take: refused before anything runs (docs/design.md §2.9).
#include "arcverify/methods/catalogue.hpp"

namespace arcverify {

// Refuses a valid case the method cannot take with these overrides (InvalidInput naming the
// method and its range): a general polynomial past its family's degrees. run_method reports such
// a case as invalid without solving it.
void check_method_takes(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides);

}  // namespace arcverify

#pragma once
// The optimizer methods (Ipopt and NLopt) as registry entries. Ipopt and NLopt headers appear
// only in their adapters' sources.
#include <vector>

#include "arcverify/verify/registry.hpp"

namespace arcverify {

std::vector<MethodSpec> optimizer_methods();

}  // namespace arcverify

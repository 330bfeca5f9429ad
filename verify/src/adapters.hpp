#pragma once
// Internal: the optimizer adapters. They only translate between the shared formulation and
// the solver's API; Ipopt and NLopt types stay inside their .cpp files.
#include <vector>

#include "arcverify/verify/registry.hpp"

namespace arcverify::detail {

MethodSpec ipopt_method();
std::vector<MethodSpec> nlopt_methods();
std::vector<MethodSpec> fault_methods();

}  // namespace arcverify::detail

#pragma once
// Internal: the optimizer adapters. They only translate between the shared formulation and the
// solver's API; Ipopt and NLopt types stay inside their .cpp files.
#include <string>
#include <vector>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify::detail {

MethodSpec ipopt_method();
std::vector<MethodSpec> nlopt_methods();

std::string ipopt_version();
std::string nlopt_version();

}  // namespace arcverify::detail

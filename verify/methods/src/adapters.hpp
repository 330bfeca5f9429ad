#pragma once
// Internal: the optimizer adapters. They only translate between the shared formulation and the
// solver's API; Ipopt and NLopt types stay inside their .cpp files.
#include <string>
#include <vector>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify::detail {

MethodSpec ipopt_method();
std::vector<MethodSpec> nlopt_methods();
// The best-possible methods (DESIGN §7): the general polynomial by Ipopt and by SLSQP.
MethodSpec general_poly_method();
MethodSpec general_poly_slsqp_method();
MethodSpec limit_transcription_method();
// physical_limit and the two above, in report order.
std::vector<MethodSpec> best_possible_methods();

std::string ipopt_version();
std::string nlopt_version();

}  // namespace arcverify::detail

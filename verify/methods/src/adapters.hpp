#pragma once
// Internal: the optimizer adapters. They only translate between the shared formulation and the
// solver's API; Ipopt and NLopt types stay inside their .cpp files.
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify::detail {

MethodSpec ipopt_method();
std::vector<MethodSpec> nlopt_methods();
// `nlopt:NAME`: any NLopt algorithm that can take this problem, its formulation chosen from what
// it supports (nlopt_algorithms.hpp). Throws InvalidInput for one that cannot, with the list of
// those that can.
bool is_nlopt_algorithm_method(std::string_view method);
MethodSpec nlopt_algorithm_method(const std::string& method);
std::vector<std::string> nlopt_algorithm_method_names();
// The best-possible methods (docs/design.md §2.9): the general polynomial by Ipopt and by SLSQP.
MethodSpec general_poly_method();
MethodSpec general_poly_slsqp_method();
MethodSpec limit_transcription_method();
// physical_limit and the two above, in report order.
std::vector<MethodSpec> best_possible_methods();

std::string ipopt_version();
std::string nlopt_version();

}  // namespace arcverify::detail

#pragma once
// The fields of a result line (result_line.hpp) as JSON, which `arcverify solve --format json`
// prints too: a case, a method's result and its options, every number with round-trip precision,
// NaN and infinities as null. And `Json`, the document type of every record.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

using Json = nlohmann::ordered_json;

Json case_to_json(const Problem& problem);
Json result_to_json(const MethodResult& result);
// A method's options as one JSON object, in their order.
Json options_to_json(const Options& options);
Json solve_to_json(const Problem& problem, const std::vector<MethodResult>& results);

Problem case_from_json(const Json& j);
MethodResult result_from_json(const Json& j);

// Round-trip text for a double (nlohmann's shortest form; NaN and infinities as null).
std::string number_text(double value);

}  // namespace arcverify

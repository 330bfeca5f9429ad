#pragma once
// junit.xml: a suite per method, a test case per (method, check) with its counts; a check with
// a new flag is a failure listing its worst cases, one with only known flags a skip naming the
// findings. Its size does not grow with the number of results.
#include <span>
#include <string>

#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/comparison.hpp"

namespace arcverify::reports {

// Its test cases are the checks of `checks` that apply to each method (checks.hpp).
std::string junit_xml(const Comparison& comparison,
                      std::span<const CheckSpec> checks = check_table());

}  // namespace arcverify::reports
